#include "fake_gpiochip.hpp"

#include <fcntl.h>
#include <linux/gpio.h>
#include <poll.h>
#include <umockdev.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace kiosk::test {
namespace {

constexpr int kHandleNodes = 8;  // output handles one chip can give out at once

// One testbed per process: umockdev_testbed_new points the preload at a fresh root, which
// the testbed removes when it is freed at exit.
UMockdevTestbed* testbed() {
  struct Bed {
    UMockdevTestbed* bed = umockdev_testbed_new();
    ~Bed() { g_object_unref(bed); }
  };
  static Bed instance;
  return instance.bed;
}

void copy_name(char (&dst)[GPIO_MAX_NAME_SIZE], const std::string& src) {
  std::memset(dst, 0, sizeof dst);
  std::strncpy(dst, src.c_str(), sizeof dst - 1);
}

struct Line {
  std::string name;
  int value = 0;  // physical level
  int writes = 0;
  FakeLineRequest request;
  int event_write_fd = -1;  // our end of the pipe whose read end the requester got
  int handle = -1;          // the handle node that owns this output line
};

}  // namespace

struct FakeGpioChip::State {
  std::string devname, label;
  int minor = 0;
  mutable std::mutex mutex;
  std::vector<Line> lines;
  UMockdevIoctlBase* chip_handler = nullptr;
  UMockdevIoctlBase* handle_handler = nullptr;
  std::vector<std::vector<std::uint32_t>> handles = std::vector<std::vector<std::uint32_t>>(kHandleNodes);
  std::string syspath;
  bool present = false;

  std::string dev_path() const { return "/dev/" + devname; }
  // Not "gpiochip*": a program looking for chips in /dev must not find these.
  std::string handle_path(int k) const { return "/dev/fake-" + devname + "-handle" + std::to_string(k); }

  void close_events(Line& l) {
    if (l.event_write_fd >= 0) close(l.event_write_fd);
    l.event_write_fd = -1;
  }
  // An event requester releases its line by closing the fd: our pipe end then reports POLLERR.
  void forget_released_lines() {
    for (Line& l : lines) {
      if (l.event_write_fd < 0) continue;
      pollfd p{l.event_write_fd, POLLOUT, 0};
      if (poll(&p, 1, 0) == 1 && (p.revents & POLLERR)) {
        close_events(l);
        l.request = {};
      }
    }
  }

  int chipinfo(gpiochip_info& info) const {
    copy_name(info.name, devname);
    copy_name(info.label, label);
    info.lines = static_cast<std::uint32_t>(lines.size());
    return 0;
  }

  int lineinfo(gpioline_info& info) const {
    if (info.line_offset >= lines.size()) return EINVAL;
    const Line& l = lines[info.line_offset];
    info.flags = 0;
    if (l.request.requested) {
      info.flags |= GPIOLINE_FLAG_KERNEL;  // "in use", as the kernel marks a requested line
      if (l.request.is_output) info.flags |= GPIOLINE_FLAG_IS_OUT;
      if (l.request.handle_flags & GPIOHANDLE_REQUEST_ACTIVE_LOW) info.flags |= GPIOLINE_FLAG_ACTIVE_LOW;
      if (l.request.handle_flags & GPIOHANDLE_REQUEST_BIAS_PULL_UP) info.flags |= GPIOLINE_FLAG_BIAS_PULL_UP;
      if (l.request.handle_flags & GPIOHANDLE_REQUEST_BIAS_PULL_DOWN) info.flags |= GPIOLINE_FLAG_BIAS_PULL_DOWN;
      if (l.request.handle_flags & GPIOHANDLE_REQUEST_BIAS_DISABLE) info.flags |= GPIOLINE_FLAG_BIAS_DISABLE;
    }
    copy_name(info.name, l.name);
    copy_name(info.consumer, l.request.consumer);
    return 0;
  }

  int lineevent(gpioevent_request& req) {
    if (req.lineoffset >= lines.size()) return EINVAL;
    Line& l = lines[req.lineoffset];
    if (l.request.requested) return EBUSY;
    if (!(req.handleflags & GPIOHANDLE_REQUEST_INPUT) || (req.handleflags & GPIOHANDLE_REQUEST_OUTPUT)) return EINVAL;
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) return errno;
    l.event_write_fd = fds[1];
    l.request = {true, false, req.handleflags, req.eventflags, req.consumer_label};
    req.fd = fds[0];
    return 0;
  }

  int linehandle(gpiohandle_request& req) {
    if (req.lines == 0 || req.lines > GPIOHANDLES_MAX) return EINVAL;
    for (std::uint32_t i = 0; i < req.lines; ++i) {
      if (req.lineoffsets[i] >= lines.size()) return EINVAL;
      if (lines[req.lineoffsets[i]].request.requested) return EBUSY;
    }
    const auto free_node = std::find_if(handles.begin(), handles.end(), [](const auto& h) { return h.empty(); });
    if (free_node == handles.end()) return ENOMEM;
    const int k = static_cast<int>(free_node - handles.begin());
    // Opened here, in the test process: the preload connects it to handle_handler.
    const int fd = open(handle_path(k).c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) return errno;
    const bool out = req.flags & GPIOHANDLE_REQUEST_OUTPUT;
    for (std::uint32_t i = 0; i < req.lines; ++i) {
      Line& l = lines[req.lineoffsets[i]];
      l.request = {true, out, req.flags, 0, req.consumer_label};
      l.handle = k;
      if (out) set_logical(l, req.default_values[i]);
      free_node->push_back(req.lineoffsets[i]);
    }
    req.fd = fd;
    return 0;
  }

  void set_logical(Line& l, int logical) {
    const bool low = l.request.handle_flags & GPIOHANDLE_REQUEST_ACTIVE_LOW;
    l.value = (logical != 0) != low ? 1 : 0;
    ++l.writes;
  }

  int handle_values(int k, unsigned long request, gpiohandle_data& data) {
    std::vector<std::uint32_t>& offsets = handles[static_cast<std::size_t>(k)];
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      Line& l = lines[offsets[i]];
      if (request == GPIOHANDLE_SET_LINE_VALUES_IOCTL) {
        if (!l.request.is_output) return EPERM;
        set_logical(l, data.values[i]);
      } else {
        const bool low = l.request.handle_flags & GPIOHANDLE_REQUEST_ACTIVE_LOW;
        data.values[i] = static_cast<std::uint8_t>((l.value != 0) != low);
      }
    }
    return 0;
  }
};

namespace {

template <class T, class Fn>
bool answer(UMockdevIoctlClient* client, Fn fn) {
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  GError* error = nullptr;
  UMockdevIoctlData* data = umockdev_ioctl_data_resolve(arg, 0, sizeof(T), &error);
  if (!data) {
    g_clear_error(&error);
    umockdev_ioctl_client_complete(client, -1, EFAULT);
    return true;
  }
  T value;
  std::memcpy(&value, data->data, sizeof(T));
  const int err = fn(value);
  if (err == 0) std::memcpy(data->data, &value, sizeof(T));
  umockdev_ioctl_client_complete(client, err == 0 ? 0 : -1, err);
  return true;
}

gboolean on_chip_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer user) {
  auto* s = static_cast<FakeGpioChip::State*>(user);
  std::lock_guard lock(s->mutex);
  if (!s->present) {  // an fd opened before the chip went: the kernel answers ENODEV
    umockdev_ioctl_client_complete(client, -1, ENODEV);
    return true;
  }
  s->forget_released_lines();
  switch (umockdev_ioctl_client_get_request(client)) {
    case GPIO_GET_CHIPINFO_IOCTL:
      return answer<gpiochip_info>(client, [s](gpiochip_info& v) { return s->chipinfo(v); });
    case GPIO_GET_LINEINFO_IOCTL:
      return answer<gpioline_info>(client, [s](gpioline_info& v) { return s->lineinfo(v); });
    case GPIO_GET_LINEEVENT_IOCTL:
      return answer<gpioevent_request>(client, [s](gpioevent_request& v) { return s->lineevent(v); });
    case GPIO_GET_LINEHANDLE_IOCTL:
      return answer<gpiohandle_request>(client, [s](gpiohandle_request& v) { return s->linehandle(v); });
    default:
      umockdev_ioctl_client_complete(client, -1, ENOTTY);
      return true;
  }
}

int handle_index(const FakeGpioChip::State& s, UMockdevIoctlClient* client) {
  const std::string node = umockdev_ioctl_client_get_devnode(client);
  for (int k = 0; k < kHandleNodes; ++k)
    if (node == s.handle_path(k)) return k;
  return -1;
}

gboolean on_handle_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer user) {
  auto* s = static_cast<FakeGpioChip::State*>(user);
  std::lock_guard lock(s->mutex);
  if (!s->present) {
    umockdev_ioctl_client_complete(client, -1, ENODEV);
    return true;
  }
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  const int k = handle_index(*s, client);
  if (k < 0 || (request != GPIOHANDLE_SET_LINE_VALUES_IOCTL && request != GPIOHANDLE_GET_LINE_VALUES_IOCTL)) {
    umockdev_ioctl_client_complete(client, -1, ENOTTY);
    return true;
  }
  return answer<gpiohandle_data>(client,
                                 [s, k, request](gpiohandle_data& v) { return s->handle_values(k, request, v); });
}

void attach(const std::string& path, UMockdevIoctlBase* handler) {
  GError* error = nullptr;
  if (!umockdev_testbed_attach_ioctl(testbed(), path.c_str(), handler, &error)) {
    const std::string message = error ? error->message : "unknown";
    g_clear_error(&error);
    throw std::runtime_error("umockdev: cannot attach " + path + ": " + message);
  }
}

}  // namespace

bool FakeGpioChip::available() {
  const char* preload = std::getenv("LD_PRELOAD");
  return preload && std::strstr(preload, "libumockdev-preload");
}

FakeGpioChip::FakeGpioChip(std::string devname, std::string label, std::vector<std::string> line_names)
    : state_(std::make_unique<State>()) {
  static int next_minor = 0;
  state_->devname = std::move(devname);
  state_->label = std::move(label);
  state_->minor = next_minor++;
  for (std::string& n : line_names) state_->lines.push_back(Line{std::move(n)});
  state_->chip_handler = umockdev_ioctl_base_new();
  g_signal_connect(state_->chip_handler, "handle-ioctl", G_CALLBACK(on_chip_ioctl), state_.get());
  state_->handle_handler = umockdev_ioctl_base_new();
  g_signal_connect(state_->handle_handler, "handle-ioctl", G_CALLBACK(on_handle_ioctl), state_.get());
  reappear();
}

FakeGpioChip::~FakeGpioChip() {
  vanish();
  g_object_unref(state_->chip_handler);
  g_object_unref(state_->handle_handler);
}

std::string FakeGpioChip::path() const { return state_->dev_path(); }

void FakeGpioChip::reappear() {
  if (state_->present) return;
  // "N:" makes the /dev node (a plain file: umockdev fakes its stat as a char device from
  // .node); libgpiod compares the sysfs "dev" attribute, newline included, with its st_rdev.
  const std::string dev = "254:" + std::to_string(state_->minor);
  const std::string record = "P: /devices/platform/" + state_->devname + "\nN: " + state_->devname +
                             "=00\nE: DEVNAME=" + state_->dev_path() + "\nE: SUBSYSTEM=gpio\nA: dev=" + dev + "\n";
  GError* error = nullptr;
  if (!umockdev_testbed_add_from_string(testbed(), record.c_str(), &error)) {
    const std::string message = error ? error->message : "unknown";
    g_clear_error(&error);
    throw std::runtime_error("umockdev: cannot add " + state_->devname + ": " + message);
  }
  state_->syspath = "/sys/devices/platform/" + state_->devname;
  umockdev_testbed_set_attribute(testbed(), state_->syspath.c_str(), "dev", (dev + "\n").c_str());
  attach(state_->dev_path(), state_->chip_handler);
  // A handle node is a plain file in the testbed's /dev that umockdev connects to the handler.
  gchar* root = umockdev_testbed_get_root_dir(testbed());
  for (int k = 0; k < kHandleNodes; ++k) {
    g_file_set_contents((std::string(root) + state_->handle_path(k)).c_str(), "", 0, nullptr);
    attach(state_->handle_path(k), state_->handle_handler);
  }
  g_free(root);
  std::lock_guard lock(state_->mutex);
  state_->present = true;
}

// `present` is written under the mutex (the handlers read it on umockdev's thread) and only
// by the test thread, which may read it without.
void FakeGpioChip::vanish() {
  if (!state_->present) return;
  umockdev_testbed_detach_ioctl(testbed(), state_->dev_path().c_str(), nullptr);
  for (int k = 0; k < kHandleNodes; ++k)
    umockdev_testbed_detach_ioctl(testbed(), state_->handle_path(k).c_str(), nullptr);
  umockdev_testbed_remove_device(testbed(), state_->syspath.c_str());
  std::lock_guard lock(state_->mutex);
  state_->present = false;
  for (Line& l : state_->lines) {
    state_->close_events(l);  // the requester's fd hangs up, as on an unplugged chip
    l.request = {};
    l.handle = -1;
  }
  for (auto& h : state_->handles) h.clear();
}

void FakeGpioChip::hold_line(std::uint32_t offset, const std::string& consumer) {
  std::lock_guard lock(state_->mutex);
  state_->lines.at(offset).request = {true, false, GPIOHANDLE_REQUEST_INPUT, 0, consumer};
}

bool FakeGpioChip::inject_edge(std::uint32_t offset, bool rising, std::uint64_t timestamp_ns) {
  std::lock_guard lock(state_->mutex);
  Line& l = state_->lines.at(offset);
  l.value = rising ? 1 : 0;
  if (l.event_write_fd < 0) return false;
  gpioevent_data ev{};
  ev.timestamp = timestamp_ns;
  // The v1 uAPI reports the logical edge: on an active-low line a falling level is RISING.
  const bool low = l.request.handle_flags & GPIOHANDLE_REQUEST_ACTIVE_LOW;
  ev.id = rising != low ? GPIOEVENT_EVENT_RISING_EDGE : GPIOEVENT_EVENT_FALLING_EDGE;
  return write(l.event_write_fd, &ev, sizeof ev) == static_cast<ssize_t>(sizeof ev);
}

int FakeGpioChip::physical_value(std::uint32_t offset) const {
  std::lock_guard lock(state_->mutex);
  return state_->lines.at(offset).value;
}

int FakeGpioChip::value_writes(std::uint32_t offset) const {
  std::lock_guard lock(state_->mutex);
  return state_->lines.at(offset).writes;
}

FakeLineRequest FakeGpioChip::request_of(std::uint32_t offset) const {
  std::lock_guard lock(state_->mutex);
  state_->forget_released_lines();
  return state_->lines.at(offset).request;
}

}  // namespace kiosk::test
