// The command transaction against a scripted bulk pipe: payload and completion, sequence
// numbers, the single retry after a timeout / premature / wrong completion, stale completions
// skipped, a command that never completes, the sensor gone; every error names the command.
#include <gtest/gtest.h>

#include <deque>

#include "hal/kinect2/bytes.hpp"
#include "hal/kinect2/command_channel.hpp"

namespace kiosk::hal::kinect2 {
namespace {

// Answers each request like a sensor unless told otherwise per request index.
class ScriptedPipe final : public BulkPipe {
 public:
  enum class Fault {
    kNone,
    kTimeoutCompletion,
    kPrematureCompletion,
    kWrongSequence,
    kShortResponse,
    kGone,
    kStaleFirst
  };
  std::vector<Fault> faults;  // per request, in order
  std::vector<DecodedRequest> requests;
  std::vector<std::uint8_t> payload = std::vector<std::uint8_t>(64, 0xAB);

  TransferResult write(std::span<const std::uint8_t> bytes, unsigned) override {
    auto r = decode_request(bytes);
    EXPECT_TRUE(r);
    requests.push_back(*r);
    const Fault f = requests.size() <= faults.size() ? faults[requests.size() - 1] : Fault::kNone;
    if (f == Fault::kGone) return {TransferStatus::kNoDevice, 0, "LIBUSB_ERROR_NO_DEVICE"};
    if (f == Fault::kStaleFirst) queue_.push_back(to_vector(encode_completion(r->sequence - 1)));
    if (r->max_response_bytes > 0) {
      if (f == Fault::kPrematureCompletion) {
        queue_.push_back(to_vector(encode_completion(r->sequence)));
        return {TransferStatus::kOk, bytes.size(), ""};
      }
      auto p = payload;
      if (p.size() > r->max_response_bytes) p.resize(r->max_response_bytes);
      if (f == Fault::kShortResponse) p.resize(3);
      queue_.push_back(p);
    }
    if (f == Fault::kTimeoutCompletion) queue_.push_back({});  // marker: time out
    else queue_.push_back(to_vector(encode_completion(f == Fault::kWrongSequence ? r->sequence + 9 : r->sequence)));
    return {TransferStatus::kOk, bytes.size(), ""};
  }
  TransferResult read(std::span<std::uint8_t> bytes, unsigned) override {
    if (queue_.empty()) return {TransferStatus::kTimeout, 0, "LIBUSB_ERROR_TIMEOUT"};
    auto next = queue_.front();
    queue_.pop_front();
    if (next.empty()) return {TransferStatus::kTimeout, 0, "LIBUSB_ERROR_TIMEOUT"};
    const std::size_t n = std::min(next.size(), bytes.size());
    std::copy_n(next.begin(), n, bytes.begin());
    return {TransferStatus::kOk, n, ""};
  }

 private:
  static std::vector<std::uint8_t> to_vector(std::span<const std::uint8_t> s) { return {s.begin(), s.end()}; }
  std::deque<std::vector<std::uint8_t>> queue_;
};

TEST(Kinect2Channel, PayloadThenCompletionAndSequencesIncrease) {
  ScriptedPipe pipe;
  CommandChannel channel(pipe, "kinect2 test");
  auto r = channel.run(Command::kReadFirmwareVersions, 0x200, 64);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->size(), 64u);
  EXPECT_EQ((*r)[0], 0xAB);
  EXPECT_TRUE(channel.run_simple(Command::kInitStreams));
  ASSERT_EQ(pipe.requests.size(), 2u);
  EXPECT_EQ(pipe.requests[0].sequence, 0u);
  EXPECT_EQ(pipe.requests[1].sequence, 1u);
  EXPECT_EQ(pipe.requests[1].command, 0x09u);
  EXPECT_EQ(channel.retries(), 0u);
}

TEST(Kinect2Channel, OneRetryAfterEachKindOfBadAnswer) {
  for (auto fault : {ScriptedPipe::Fault::kTimeoutCompletion, ScriptedPipe::Fault::kPrematureCompletion,
                     ScriptedPipe::Fault::kWrongSequence, ScriptedPipe::Fault::kShortResponse}) {
    ScriptedPipe pipe;
    pipe.faults = {fault};
    CommandChannel channel(pipe, "kinect2 test");
    auto r = channel.run(Command::kReadStatus, 4, 4, std::array<std::uint32_t, 1>{0x090000});
    ASSERT_TRUE(r) << static_cast<int>(fault) << ": " << r.error().message;
    EXPECT_EQ(pipe.requests.size(), 2u);
    EXPECT_EQ(channel.retries(), 1u);
  }
}

TEST(Kinect2Channel, NeverCompletingCommandFailsNamingIt) {
  ScriptedPipe pipe;
  pipe.faults = {ScriptedPipe::Fault::kTimeoutCompletion, ScriptedPipe::Fault::kTimeoutCompletion};
  CommandChannel channel(pipe, "kinect2 057120633647");
  const Status s = channel.run_simple(Command::kInitStreams);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("kinect2 057120633647: INIT_STREAMS: no completion within 1000 ms"),
            std::string::npos)
      << s.error().message;
  EXPECT_NE(s.error().message.find("retry"), std::string::npos);
  EXPECT_EQ(pipe.requests.size(), 2u);
}

TEST(Kinect2Channel, StaleCompletionOfAnEarlierRequestIsSkipped) {
  ScriptedPipe pipe;
  pipe.faults = {ScriptedPipe::Fault::kNone, ScriptedPipe::Fault::kStaleFirst};
  CommandChannel channel(pipe, "k");
  EXPECT_TRUE(channel.run_simple(Command::kSetMode, std::array<std::uint32_t, 4>{1, 0, 0, 0}));
  auto r = channel.run(Command::kReadData0x26, 0x10, 4);
  EXPECT_TRUE(r) << r.error().message;
  EXPECT_EQ(channel.retries(), 0u);
}

TEST(Kinect2Channel, GoneSensorIsNotRetried) {
  ScriptedPipe pipe;
  pipe.faults = {ScriptedPipe::Fault::kGone};
  CommandChannel channel(pipe, "k");
  const Status s = channel.run_simple(Command::kStop);
  ASSERT_FALSE(s);
  EXPECT_TRUE(channel.device_gone());
  EXPECT_NE(s.error().message.find("STOP: sensor gone"), std::string::npos) << s.error().message;
  EXPECT_EQ(pipe.requests.size(), 1u);
  EXPECT_FALSE(channel.run_simple(Command::kStop));
  EXPECT_EQ(pipe.requests.size(), 1u);
}

}  // namespace
}  // namespace kiosk::hal::kinect2
