// Hot swap of content without a reboot: the hand-off between the update agent, a loader thread
// and the tick thread. The content type (firmware's Content: mapped blobs + every route planned)
// is a template parameter, so this stays free of the rest of firmware/.
//
//   agent thread:  offer(choice)            new content was installed into a slot
//   loader thread: start_content_run() (counts the trial run), Loader(choice) (maps, validates
//                  and plans everything), then publishes it; a loader failure rolls back with the
//                  reason recorded; a loader that returns null (no error) leaves the content
//                  installed to run from the next boot
//   tick thread:   take_ready()             at the attract state only; an atomic exchange: no
//                  lock, no allocation
//                  retire(old)              the old content is freed on the loader thread
//   after frames rendered on it: confirm_healthy() -> mark_good() on the loader thread; or
//                  report_unhealthy(why) -> roll_back(why) and the previous slot is offered
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "firmware/update/content_run.hpp"
#include "core/result.hpp"
#include "firmware/update/update_config.hpp"

namespace kiosk::update {

template <class Content>
class ContentSwap {
 public:
  using Loader = std::function<Result<std::unique_ptr<Content>>(const ContentChoice& choice)>;
  // Called on the loader thread with one line for the log/status (never on the tick thread).
  using Reporter = std::function<void(const std::string&)>;

  ContentSwap(UpdateConfig config, Loader loader, Reporter report)
      : config_(std::move(config)),
        loader_(std::move(loader)),
        report_(std::move(report)),
        worker_([this] { run(); }) {}
  ~ContentSwap() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    worker_.join();
    delete ready_.exchange(nullptr);
    delete retired_.exchange(nullptr);
  }
  ContentSwap(const ContentSwap&) = delete;
  ContentSwap& operator=(const ContentSwap&) = delete;

  // New content is in a slot (install_bundle() succeeded): load it off the tick thread.
  void offer() {
    signal([this] { offered_ = true; });
  }

  // Tick thread, at attract: the loaded content, or nullptr. Lock-free, allocation-free.
  std::unique_ptr<Content> take_ready() {
    Content* c = ready_.exchange(nullptr, std::memory_order_acq_rel);
    return std::unique_ptr<Content>(c);
  }
  // Tick thread: hands the content it stopped using to the loader thread to free. Lock-free
  // (notify_one takes no lock); only a second retire within one loader wake-up frees the first
  // here.
  void retire(std::unique_ptr<Content> old) {
    delete retired_.exchange(old.release(), std::memory_order_acq_rel);
    wake_.notify_one();
  }

  // Health check results for the content taken last (any thread but the tick thread's hot path:
  // both only set a flag and wake the loader).
  void confirm_healthy() {
    signal([this] { healthy_ = true; });
  }
  void report_unhealthy(std::string why) {
    signal([this, w = std::move(why)]() mutable { unhealthy_ = std::move(w); });
  }

  bool busy() const { return busy_.load(); }

 private:
  template <class F>
  void signal(F&& change) {
    {
      std::lock_guard lock(mutex_);
      change();
    }
    wake_.notify_one();
  }

  void load_offered() {
    auto choice = start_content_run(config_);
    if (!choice) return report_("content swap: " + choice.error().message);
    if (!choice->note.empty()) report_("content swap: " + choice->note);
    auto loaded = loader_(*choice);
    if (!loaded) {
      auto back = roll_back(config_, "new content failed to load: " + loaded.error().message);
      report_(back ? back->note : "content swap: " + loaded.error().message + "; " + back.error().message);
      if (back) offered_ = true;  // bring the previous slot back too
      return;
    }
    if (!*loaded)
      return report_("content swap: v" + std::to_string(choice->version) + " in slot " + slot_name(choice->slot) +
                     " cannot replace the running content without a restart; it runs from the next boot");
    delete ready_.exchange(loaded->release(), std::memory_order_acq_rel);  // an untaken older one goes
    report_("content swap: v" + std::to_string(choice->version) + " from slot " + slot_name(choice->slot) +
            " loaded; switching at the next attract state");
  }

  // Until stopped; a health result given just before the stop is still recorded.
  void run() {
    std::unique_lock lock(mutex_);
    for (bool last = false; !last;) {
      if (!stop_) wake_.wait_for(lock, std::chrono::milliseconds(100));
      last = stop_;
      delete retired_.exchange(nullptr, std::memory_order_acq_rel);
      if (offered_ && !last) {
        offered_ = false;
        busy_ = true;
        lock.unlock();
        load_offered();
        lock.lock();
        busy_ = false;
      }
      if (healthy_) {
        healthy_ = false;
        if (Status s = mark_good(config_); !s) report_("content swap: " + s.error().message);
        else report_("content swap: health check passed");
      }
      if (unhealthy_) {
        const std::string why = *unhealthy_;
        unhealthy_.reset();
        auto back = roll_back(config_, why);
        report_(back ? back->note : "content swap: " + back.error().message);
        if (back) offered_ = true;
      }
    }
  }

  UpdateConfig config_;
  Loader loader_;
  Reporter report_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false, offered_ = false, healthy_ = false;
  std::optional<std::string> unhealthy_;
  std::atomic<bool> busy_{false};
  std::atomic<Content*> ready_{nullptr};
  std::atomic<Content*> retired_{nullptr};
  std::thread worker_;  // last: started once everything above exists
};

}  // namespace kiosk::update
