// The event log (firmware/service/): every kind has its own fixed MESSAGE_ID and a priority;
// the journal's fields and the stderr lines are formatted from one record; the logger carries
// events from the tick thread to the sink in order, counts what a full queue drops and says so;
// posting allocates nothing; the Guide's events become state, visit and request lines; STATUS=
// is sent on a change only.
#include <gtest/gtest.h>
#include <syslog.h>

#include <thread>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "firmware/loop/alloc_counter.hpp"
#include "firmware/service/event_logger.hpp"
#include "firmware/service/log_observer.hpp"
#include "firmware/service/service_status.hpp"

namespace kiosk::firmware {
namespace {

struct CapturedRecord {
  int priority;
  std::string message_id, message, event;
  std::vector<std::pair<std::string, std::string>> fields;
};

// A sink that keeps what it is given; `hold()` makes write() wait until `release()`.
class CaptureSink final : public LogSink {
 public:
  void write(const LogRecord& r) override {
    std::unique_lock lock(mutex_);
    entered_ = true;
    written_.notify_all();
    blocked_.wait(lock, [this] { return !held_; });
    std::string event;
    for (const auto& [k, v] : r.fields)
      if (k == "KIOSK_EVENT") event = v;
    records_.push_back({r.priority, std::string(r.message_id), r.message, event, r.fields});
    written_.notify_all();
  }
  void hold() {
    std::lock_guard lock(mutex_);
    held_ = true;
  }
  void wait_until_entered() {
    std::unique_lock lock(mutex_);
    written_.wait(lock, [this] { return entered_; });
  }
  void release() {
    {
      std::lock_guard lock(mutex_);
      held_ = false;
    }
    blocked_.notify_all();
  }
  std::vector<CapturedRecord> records() {
    std::lock_guard lock(mutex_);
    return records_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable blocked_, written_;
  bool held_ = false, entered_ = false;
  std::vector<CapturedRecord> records_;
};

std::string field(const CapturedRecord& r, const std::string& key) {
  for (const auto& [k, v] : r.fields)
    if (k == key) return v;
  return "<none>";
}

TEST(ServiceLog, EveryKindHasItsOwnMessageIdAndAPriority) {
  std::set<std::string> ids, names;
  for (int k = 0; k < static_cast<int>(LogKind::kCount); ++k) {
    const LogKindInfo& info = log_kind_info(static_cast<LogKind>(k));
    ASSERT_EQ(info.message_id.size(), 32u) << info.name;
    EXPECT_TRUE(std::all_of(info.message_id.begin(), info.message_id.end(), [](char c) {
      return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
    })) << info.message_id;
    EXPECT_GE(info.priority, LOG_ERR);
    EXPECT_LE(info.priority, LOG_INFO) << "nothing at debug: nothing is logged per tick";
    ids.insert(std::string(info.message_id));
    names.insert(std::string(info.name));
  }
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(LogKind::kCount));
  EXPECT_EQ(names.size(), static_cast<std::size_t>(LogKind::kCount));
  // Shipped ids never change (operators' queries name them).
  EXPECT_EQ(log_kind_info(LogKind::kVisitEnded).message_id, "d753b5bd85cf431c8e389150f50eac6c");
  EXPECT_EQ(log_kind_info(LogKind::kDepthLost).priority, LOG_WARNING);
  EXPECT_EQ(log_kind_info(LogKind::kBackendError).priority, LOG_ERR);
}

TEST(ServiceLog, AVisitEndedRecordCarriesItsFieldsToTheJournal) {
  LogEvent e;
  e.kind = LogKind::kVisitEnded;
  e.tick = 420;
  e.a = 3, e.b = 4, e.c = 2, e.flag = false, e.value = 12.5;
  e.set_text("Library");
  const LogRecord r = format_event(e);
  EXPECT_EQ(r.priority, LOG_INFO);
  EXPECT_EQ(r.message, "visit ended: Library (3), 2 of 4 legs explained, interrupted, 12.5 s");
  const std::vector<std::string> f = journal_fields(r, "guide-appliance");
  const std::vector<std::string> head{"MESSAGE=" + r.message, "PRIORITY=6",
                                      "MESSAGE_ID=d753b5bd85cf431c8e389150f50eac6c",
                                      "SYSLOG_IDENTIFIER=guide-appliance"};
  ASSERT_GE(f.size(), head.size());
  EXPECT_TRUE(std::equal(head.begin(), head.end(), f.begin()));
  for (const char* want : {"KIOSK_EVENT=visit-ended", "KIOSK_TICK=420", "KIOSK_DESTINATION=3", "KIOSK_LEGS=4",
                           "KIOSK_LEGS_EXPLAINED=2", "KIOSK_COMPLETED=0", "KIOSK_DURATION_S=12.500"})
    EXPECT_NE(std::find(f.begin(), f.end(), want), f.end()) << want;
}

TEST(ServiceLog, StderrLinesArePlainOrCarryThePriorityPrefix) {
  LogEvent e;
  e.kind = LogKind::kDepthLost;
  e.set_text("usb: device gone");
  const LogRecord r = format_event(e);
  EXPECT_EQ(StderrSink::line(r, StderrSink::Style::kPlain),
            "guide-appliance: depth sensor lost: usb: device gone; guide on buttons only\n");
  EXPECT_EQ(StderrSink::line(r, StderrSink::Style::kPriorityPrefix).rfind("<4>guide-appliance: depth sensor lost", 0),
            0u);
}

TEST(ServiceLog, LongTextIsCutNotOverrun) {
  LogEvent e;
  e.set_text(std::string(1000, 'x'));
  EXPECT_EQ(std::string(e.text).size(), LogEvent::kTextBytes - 1);
}

TEST(ServiceLog, TheLoggerWritesEverythingInOrderAndPostingAllocatesNothing) {
  auto sink = std::make_shared<CaptureSink>();
  EventLogger logger(sink);
  ASSERT_TRUE(alloc_counter::installed());
  const std::uint64_t before = alloc_counter::count();
  {
    alloc_counter::CountedScope counted;
    for (int i = 0; i < 50; ++i) {
      LogEvent e;
      e.kind = LogKind::kStateEntered;
      e.tick = static_cast<std::uint64_t>(i + 1);
      e.a = i % 6;
      logger.post(e);
    }
  }
  EXPECT_EQ(alloc_counter::count(), before);
  logger.stop();
  const auto records = sink->records();
  ASSERT_EQ(records.size(), 50u);
  for (int i = 0; i < 50; ++i)
    EXPECT_EQ(field(records[static_cast<std::size_t>(i)], "KIOSK_TICK"), std::to_string(i + 1));
  EXPECT_EQ(records[4].message, "state explain");
  EXPECT_EQ(records[4].message_id, "4e357bfd54b9437db10a6f460016375b");
  EXPECT_EQ(logger.dropped(), 0u);
}

TEST(ServiceLog, AFullQueueDropsWithoutBlockingAndSaysHowMany) {
  auto sink = std::make_shared<CaptureSink>();
  EventLogger logger(sink);
  sink->hold();  // the logger thread stalls in its first write
  LogEvent first;
  first.kind = LogKind::kReady;
  logger.post(first);
  sink->wait_until_entered();  // `first` is out of the ring, the logger thread blocked in write
  const std::size_t posted = EventLogger::kQueueCapacity + 40;
  std::size_t refused = 0;
  for (std::size_t i = 0; i < posted; ++i) {
    LogEvent e;
    e.kind = LogKind::kRequestRejected;
    if (!logger.post(e)) ++refused;
  }
  EXPECT_EQ(refused, 40u) << "the ring holds kQueueCapacity while the logger is stuck";
  EXPECT_EQ(logger.dropped(), refused);
  sink->release();
  logger.stop();
  const auto records = sink->records();
  EXPECT_EQ(records.size(), 1 + posted - refused + 1);
  EXPECT_EQ(records.back().event, "events-dropped");
  EXPECT_EQ(field(records.back(), "KIOSK_DROPPED"), std::to_string(refused));
}

TEST(ServiceLog, EventsFromOtherThreadsAreWrittenToo) {
  auto sink = std::make_shared<CaptureSink>();
  EventLogger logger(sink);
  std::thread other([&logger] {
    LogEvent e;
    e.kind = LogKind::kUpdateFailed;
    e.set_text("update from inbox:x.bundle: signature does not verify");
    logger.post_from_any_thread(e);
  });
  other.join();
  logger.stop();
  const auto records = sink->records();
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].priority, LOG_WARNING);
  EXPECT_EQ(records[0].message_id, "a32690a24555407e9c4de0f767e77569");
}

TEST(ServiceLog, TheGuidesEventsBecomeStateVisitAndRequestLines) {
  auto sink = std::make_shared<CaptureSink>();
  EventLogger logger(sink);
  LogObserver observer(logger, 1.0 / 30);
  const std::vector<std::string> names{"Library", "Cafeteria"};
  observer.set_destination_names(&names);
  ASSERT_TRUE(alloc_counter::installed());
  const std::uint64_t before = alloc_counter::count();
  {
    alloc_counter::CountedScope counted;
    observer.state_entered(10, GuideState::kGreet);
    observer.state_entered(100, GuideState::kSelect);
    observer.request_decided(120, -1, 0.2f);
    observer.request_decided(150, 1, 0.9f);
    observer.state_entered(160, GuideState::kExplain);
    observer.route_started(160, 1, 3);
    for (int leg = 0; leg < 3; ++leg) observer.leg_traced(leg, 20.0);
    observer.route_completed();
    observer.state_entered(460, GuideState::kFarewell);
    observer.state_entered(550, GuideState::kExplain);  // a second visit, left after one leg
    observer.route_started(550, 0, 2);
    observer.leg_traced(0, 10.0);
    observer.state_entered(610, GuideState::kFarewell);
  }
  EXPECT_EQ(alloc_counter::count(), before);
  logger.stop();
  std::vector<std::string> events;
  for (const auto& r : sink->records()) events.push_back(r.event);
  const std::vector<std::string> want{"state-entered", "state-entered", "request-rejected", "request-heard",
                                      "state-entered", "visit-started", "visit-ended",      "state-entered",
                                      "state-entered", "visit-started", "visit-ended",      "state-entered"};
  EXPECT_EQ(events, want);
  const auto records = sink->records();
  EXPECT_EQ(records[3].message, "request heard: Cafeteria (1), confidence 0.90");
  EXPECT_EQ(records[6].message, "visit ended: Cafeteria (1), 3 of 3 legs explained, completed, 10.0 s");
  EXPECT_EQ(records[10].message, "visit ended: Library (0), 1 of 2 legs explained, interrupted, 2.0 s");
}

class FakeNotifier final : public hal::ServiceNotifier {
 public:
  void ready(std::string_view s) override { said.push_back("READY " + std::string(s)); }
  void status(std::string_view s) override { said.push_back(std::string(s)); }
  void watchdog() override {}
  void stopping() override {}
  std::int64_t watchdog_interval_us() const override { return 0; }
  std::vector<std::string> said;
};

TEST(ServiceStatus, OneLineSentOnAChangeOnly) {
  FakeNotifier notifier;
  ServiceStatus status(notifier);
  auto name = [](int d) { return d == 1 ? "Cafeteria" : "?"; };
  status.set_content("motion v3, map v5");
  status.observe({GuideState::kAttract, -1, false}, name);
  EXPECT_TRUE(notifier.said.empty()) << "before READY nothing is sent";
  EXPECT_EQ(status.line(), "attract; nobody present; content motion v3, map v5; depth sensor up");
  status.start();
  status.observe({GuideState::kAttract, -1, false}, name);
  EXPECT_TRUE(notifier.said.empty()) << "READY carried that line";
  status.observe({GuideState::kExplain, 1, true}, name);
  status.observe({GuideState::kExplain, 1, true}, name);
  status.set_depth(false, "usb: device gone");
  status.set_update("slot a v5 (good)");
  ASSERT_EQ(notifier.said.size(), 3u);
  EXPECT_EQ(notifier.said[0], "explain Cafeteria; visitor present; content motion v3, map v5; depth sensor up");
  EXPECT_EQ(
      notifier.said[2],
      "explain Cafeteria; visitor present; content motion v3, map v5; depth sensor lost (usb: device gone), guide "
      "on buttons only; update: slot a v5 (good)");
}

}  // namespace
}  // namespace kiosk::firmware
