#include "firmware/service/service_status.hpp"

namespace kiosk::firmware {

void ServiceStatus::set_content(const std::string& versions) {
  {
    std::lock_guard lock(mutex_);
    content_ = versions;
  }
  publish();
}

void ServiceStatus::set_depth(bool up, const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    depth_up_ = up;
    depth_why_ = why;
  }
  publish();
}

void ServiceStatus::set_update(const std::string& line) {
  {
    std::lock_guard lock(mutex_);
    update_ = line;
  }
  publish();
}

void ServiceStatus::start() {
  {
    std::lock_guard lock(mutex_);
    started_ = true;
    sent_ = compose_locked();  // READY=1 carries this line
  }
}

std::string ServiceStatus::line() const {
  std::lock_guard lock(mutex_);
  return compose_locked();
}

std::string ServiceStatus::compose_locked() const {
  std::string s(state_name(guide_.state));
  if (!destination_name_.empty()) s += " " + destination_name_;
  s += guide_.visitor_present ? "; visitor present" : "; nobody present";
  if (!content_.empty()) s += "; content " + content_;
  s += depth_up_ ? "; depth sensor up"
                 : "; depth sensor lost" + (depth_why_.empty() ? std::string() : " (" + depth_why_ + ")") +
                       ", guide on buttons only";
  if (!update_.empty()) s += "; update: " + update_;
  return s;
}

void ServiceStatus::publish() {
  std::lock_guard lock(mutex_);
  if (!started_) return;
  std::string s = compose_locked();
  if (s == sent_) return;
  sent_ = std::move(s);
  notifier_->status(sent_);
}

}  // namespace kiosk::firmware
