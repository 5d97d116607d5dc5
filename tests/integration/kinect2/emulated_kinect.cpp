#include "emulated_kinect.hpp"

#include <fcntl.h>
#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <termios.h>
#include <umockdev.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <deque>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "hal/kinect2/bytes.hpp"

namespace kiosk::hal::kinect2::emulator {

void ensure_umockdev_preload(char** argv) {
  const char* preload = getenv("LD_PRELOAD");
  if (preload && std::strstr(preload, "libumockdev-preload")) return;
  std::vector<char*> args;
  args.push_back(const_cast<char*>("umockdev-wrapper"));
  for (char** a = argv; *a; ++a) args.push_back(*a);
  args.push_back(nullptr);
  execvp("umockdev-wrapper", args.data());
  std::fprintf(stderr, "cannot run umockdev-wrapper (%s): install umockdev\n", std::strerror(errno));
  std::exit(1);
}

namespace {

constexpr std::size_t kSetupBytes = 8;
constexpr std::uint64_t kIsoPacketsPerMs = 8;

std::vector<std::uint8_t> descriptors(const DeviceOptions& o) {
  std::vector<std::uint8_t> d = {18,
                                 1,
                                 0x00,
                                 0x03,
                                 0xEF,
                                 0x02,
                                 0x01,
                                 9,
                                 0x5E,
                                 0x04,
                                 static_cast<std::uint8_t>(o.product_id),
                                 static_cast<std::uint8_t>(o.product_id >> 8),
                                 0x00,
                                 0x01,
                                 1,
                                 2,
                                 3,
                                 1};
  const std::vector<std::uint8_t> config = {
      9,    2,    88,   0, 2,    1,    0, 0x80, 0xFA, 9, 4, 0,    0, 3,    0xFF, 0, 0, 0,    7,    5,    0x02, 2,
      0x00, 0x04, 0,    6, 0x30, 0,    0, 0,    0,    7, 5, 0x81, 2, 0x00, 0x04, 0, 6, 0x30, 0,    0,    0,    0,
      7,    5,    0x83, 2, 0x00, 0x04, 0, 6,    0x30, 0, 0, 0,    0, 9,    4,    1, 0, 0,    0xFF, 0,    0,    0,
      9,    4,    1,    1, 1,    0xFF, 0, 0,    0,    7, 5, 0x84, 1, 0x00, 0x04, 1, 6, 0x30, 0x0A, 0x02, 0x00, 0x84};
  d.insert(d.end(), config.begin(), config.end());
  if (!o.has_depth_interface) d[18 + 9 + 9 + 39 + 9 + 9 + 2] = 0x85;  // if 1 alt 1 without the 0x84 endpoint
  return d;
}

struct PendingUrb {
  usbdevfs_urb* urb = nullptr;
  std::uint64_t ready_mf = 0;  // iso: ready at this device microframe
  int status = 0;
};

}  // namespace

struct EmulatedKinect::State {
  std::mutex mutex;
  DeviceOptions options;
  Scene scene;
  Faults faults;
  UMockdevTestbed* testbed = nullptr;
  std::string syspath, devnode;
  int devnum = 2;
  int pty_master = -1;
  int pty_slave = -1;    // the emulator's own end, kept full while no URB is reapable
  bool writable = true;  // what libusb's poll() sees on the node
  std::thread ticker;    // makes the node writable when an iso URB's time has come
  bool stop_ticker = false;
  UMockdevIoctlBase* handler = nullptr;
  bool gone = false;
  bool claimed[2] = {false, false};
  int alt1 = 0;
  int status_polls = 0;
  int never_completed = 0;
  std::deque<PendingUrb> ready;                         // control / bulk done, or cancelled
  std::deque<PendingUrb> bulk_in;                       // 0x81 URBs waiting for data
  std::deque<std::vector<std::uint8_t>> bulk_out_data;  // what 0x81 sends next
  std::deque<PendingUrb> iso;                           // in schedule order
  std::uint64_t iso_next_mf = 0;                        // first microframe not yet given to a URB
  bool stream_started = false;
  std::chrono::steady_clock::time_point stream_t0;
  std::unique_ptr<RawFrameEncoder> encoder;
  std::unique_ptr<IsoStreamWriter> writer;
  std::vector<std::uint16_t> depth, encoded_depth;
  RawFrame encoded;
  bool have_encoded = false;
  // options.scene_thread: the newest finished frame (guarded by scene_mutex, not mutex, so that
  // encoding never holds up the ioctl handler) and the sequence the stream is at.
  std::thread scene_worker;
  std::mutex scene_mutex;
  RawFrame scene_latest;
  std::atomic<std::uint32_t> stream_sequence{0};
  std::atomic<bool> stop_scene{false};
  void run_scene_thread();
  std::vector<CommandSeen> commands;
  std::vector<ControlSeen> controls;
  std::vector<std::pair<int, int>> alts;
  EmulatorCounters counters;
  std::uint64_t iso_urb_index = 0;

  std::uint64_t now_mf() const {
    if (!options.paced) return ~0ull >> 1;
    return static_cast<std::uint64_t>(
               std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - stream_t0)
                   .count()) /
           125;
  }
  void handle(UMockdevIoctlClient* client);
  void submit(UMockdevIoctlClient* client, usbdevfs_urb* urb);
  void control(usbdevfs_urb* urb);
  void bulk_out(usbdevfs_urb* urb);
  void feed_bulk_in();
  int submit_iso(usbdevfs_urb* urb);
  void fill_iso(usbdevfs_urb* urb);
  void reap(UMockdevIoctlClient* client);
  void discard(UMockdevIoctlClient* client, void* urb);
  void answer(const DecodedRequest& r);
  void make_writer();
  // The node's POLLOUT as the kernel gives it: set while a URB can be reaped. umockdev nodes
  // are otherwise always writable and libusb would poll in a busy loop.
  void make_ready() {
    if (writable || pty_master < 0) return;
    char buf[4096];
    while (read(pty_master, buf, sizeof buf) > 0) {
    }
    writable = true;
  }
  void make_busy() {
    if (!writable || pty_slave < 0) return;
    static const char junk[4096] = {};
    while (write(pty_slave, junk, sizeof junk) > 0) {
    }
    writable = false;
  }
  void tick() {
    std::lock_guard lock(mutex);
    if (!ready.empty() || (!iso.empty() && iso.front().ready_mf <= now_mf())) make_ready();
  }
};

namespace {

template <class T>
T* client_pointer(UMockdevIoctlClient* client) {
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  T* p;
  std::memcpy(&p, arg->data, sizeof p);
  return p;
}

gboolean on_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer user) {
  static_cast<EmulatedKinect::State*>(user)->handle(client);
  return TRUE;
}

}  // namespace

// Defined by a test that counts allocations: the emulator's own threads are not the driver's.
extern "C" void kinect2_emulator_thread_started() __attribute__((weak));

void EmulatedKinect::State::handle(UMockdevIoctlClient* client) {
  if (kinect2_emulator_thread_started) kinect2_emulator_thread_started();
  std::lock_guard lock(mutex);
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  if (request == USBDEVFS_REAPURBNDELAY) return reap(client);
  if (gone) return umockdev_ioctl_client_complete(client, -1, ENODEV);
  switch (request) {
    case USBDEVFS_GET_CAPABILITIES:
      *client_pointer<std::uint32_t>(client) = USBDEVFS_CAP_BULK_SCATTER_GATHER | USBDEVFS_CAP_BULK_CONTINUATION |
                                               USBDEVFS_CAP_NO_PACKET_SIZE_LIM | USBDEVFS_CAP_REAP_AFTER_DISCONNECT |
                                               USBDEVFS_CAP_ZERO_PACKET;
      return umockdev_ioctl_client_complete(client, 0, 0);
    case USBDEVFS_CLAIMINTERFACE:
    case USBDEVFS_RELEASEINTERFACE: {
      const unsigned itf = *client_pointer<unsigned>(client);
      if (itf > 1) return umockdev_ioctl_client_complete(client, -1, EINVAL);
      claimed[itf] = request == USBDEVFS_CLAIMINTERFACE;
      return umockdev_ioctl_client_complete(client, 0, 0);
    }
    case USBDEVFS_SETINTERFACE: {
      const auto* s = client_pointer<usbdevfs_setinterface>(client);
      if (s->interface > 1 || !claimed[s->interface] || s->altsetting > (s->interface == 1 ? 1u : 0u))
        return umockdev_ioctl_client_complete(client, -1, EINVAL);
      if (s->interface == 1) alt1 = static_cast<int>(s->altsetting);
      alts.emplace_back(static_cast<int>(s->interface), static_cast<int>(s->altsetting));
      return umockdev_ioctl_client_complete(client, 0, 0);
    }
    case USBDEVFS_SUBMITURB:
      return submit(client, client_pointer<usbdevfs_urb>(client));
    case USBDEVFS_DISCARDURB:
      return discard(client, client_pointer<void>(client));
    default:
      return umockdev_ioctl_client_complete(client, -1, ENOTTY);
  }
}

void EmulatedKinect::State::submit(UMockdevIoctlClient* client, usbdevfs_urb* urb) {
  urb->status = 0;
  urb->actual_length = 0;
  if (urb->type == USBDEVFS_URB_TYPE_CONTROL) {
    control(urb);
    make_ready();
    return umockdev_ioctl_client_complete(client, 0, 0);
  }
  if (urb->type == USBDEVFS_URB_TYPE_BULK) {
    if (!claimed[0]) return umockdev_ioctl_client_complete(client, -1, EINVAL);
    if (urb->endpoint == 0x02) bulk_out(urb);
    else if (urb->endpoint == 0x81) bulk_in.push_back({urb, 0, 0});
    else return umockdev_ioctl_client_complete(client, -1, EINVAL);
    feed_bulk_in();
    if (!ready.empty()) make_ready();
    return umockdev_ioctl_client_complete(client, 0, 0);
  }
  if (urb->type == USBDEVFS_URB_TYPE_ISO) {
    const int err = submit_iso(urb);
    if (err != 0) ++counters.iso_rejected;
    return umockdev_ioctl_client_complete(client, err ? -1 : 0, err);
  }
  umockdev_ioctl_client_complete(client, -1, EINVAL);
}

void EmulatedKinect::State::control(usbdevfs_urb* urb) {
  auto* setup = static_cast<std::uint8_t*>(urb->buffer);
  ControlSeen c{setup[0], setup[1], load_u16({setup, 8}, 2), load_u16({setup, 8}, 4), load_u16({setup, 8}, 6)};
  controls.push_back(c);
  std::uint8_t* data = setup + kSetupBytes;
  int n = 0;
  if (c.request_type == 0x80 && c.request == 6 && (c.value >> 8) == 3) {  // GET_DESCRIPTOR(string)
    std::vector<std::uint8_t> s;
    if ((c.value & 0xFF) == 0) s = {4, 3, 0x09, 0x04};
    else {
      const std::string text = (c.value & 0xFF) == 1   ? "Microsoft"
                               : (c.value & 0xFF) == 2 ? "Xbox NUI Sensor"
                                                       : options.serial;
      s = {static_cast<std::uint8_t>(2 + 2 * text.size()), 3};
      for (char ch : text) s.insert(s.end(), {static_cast<std::uint8_t>(ch), 0});
    }
    n = static_cast<int>(std::min<std::size_t>(s.size(), c.length));
    std::memcpy(data, s.data(), static_cast<std::size_t>(n));
  } else if (c.request_type == 0x80 && c.request == 0) {  // GET_STATUS
    n = std::min<int>(2, c.length);
    std::memset(data, 0, static_cast<std::size_t>(n));
  } else if ((c.request_type & 0x80) == 0 &&
             !(c.request_type == 0 && (c.request == 0x31 || c.request == 0x03 || c.request == 0x30)) &&
             !(c.request_type == 1 && c.request == 0x03)) {
    urb->status = -EPIPE;  // a request the sensor does not know: STALL
  }
  urb->actual_length = n;
  ready.push_back({urb, 0, urb->status});
}

void EmulatedKinect::State::bulk_out(usbdevfs_urb* urb) {
  auto r = decode_request({static_cast<std::uint8_t*>(urb->buffer), static_cast<std::size_t>(urb->buffer_length)});
  urb->actual_length = urb->buffer_length;
  ready.push_back({urb, 0, 0});
  if (!r) return;  // a real sensor ignores garbage
  CommandSeen seen{r->command, {r->params.begin(), r->params.begin() + static_cast<std::ptrdiff_t>(r->param_count)}};
  commands.push_back(seen);
  answer(*r);
}

void EmulatedKinect::State::answer(const DecodedRequest& r) {
  std::vector<std::uint8_t> payload;
  const DeviceTables& t = options.tables;
  switch (static_cast<Command>(r.command)) {
    case Command::kReadFirmwareVersions:
      payload = faults.firmware_answer.empty() ? encode_firmware_versions(t.firmware) : faults.firmware_answer;
      break;
    case Command::kReadHardwareInfo:
      payload.assign(kHardwareInfoBytes, 0x11);
      break;
    case Command::kReadStatus: {
      std::uint32_t v = 0;
      if (r.params[0] == kStatusReadyAddress)
        v = ++status_polls >= options.ready_after_polls ? 0x2603 : 0x2600;  // bit 0: ready
      payload.assign(4, 0);
      store_u32(payload, 0, v);
      break;
    }
    case Command::kReadDataPage:
      if (r.params[0] == kPageSerial) payload = encode_serial_page(t.serial);
      else if (r.params[0] == kPageP0Tables) payload = encode_p0_tables(t.p0);
      else if (r.params[0] == kPageDepthParams) payload = encode_depth_params(t.params);
      else payload.assign(12981, 0);
      break;
    case Command::kReadData0x26:
      payload.assign(16, 0);
      break;
    default:
      break;
  }
  if (r.max_response_bytes > 0 && !payload.empty()) {
    if (payload.size() > r.max_response_bytes) payload.resize(r.max_response_bytes);
    bulk_out_data.push_back(std::move(payload));
  }
  if (r.command == faults.never_complete_command && never_completed < faults.never_complete_times) {
    ++never_completed;
    return;
  }
  const auto c = encode_completion(r.sequence);
  bulk_out_data.emplace_back(c.begin(), c.end());
}

void EmulatedKinect::State::feed_bulk_in() {
  while (!bulk_in.empty() && !bulk_out_data.empty()) {
    PendingUrb p = bulk_in.front();
    bulk_in.pop_front();
    const auto& data = bulk_out_data.front();
    const std::size_t n = std::min(data.size(), static_cast<std::size_t>(p.urb->buffer_length));
    std::memcpy(p.urb->buffer, data.data(), n);
    p.urb->actual_length = static_cast<int>(n);
    bulk_out_data.pop_front();
    ready.push_back(p);
  }
}

void EmulatedKinect::State::make_writer() {
  if (!encoder) encoder = std::make_unique<RawFrameEncoder>(options.tables);
  depth.assign(kPixels, 0);
  writer = std::make_unique<IsoStreamWriter>([this](std::uint32_t sequence, RawFrame& frame) {
    ++counters.frames_started;
    stream_sequence.store(sequence);
    if (options.scene_thread) {
      std::lock_guard frame_lock(scene_mutex);
      std::memcpy(frame.bytes.data(), scene_latest.bytes.data(), frame.bytes.size());
      if (faults.sub_image_plan) writer->set_plan(faults.sub_image_plan(sequence));
      return;
    }
    scene(sequence, sequence / 30.0, depth);
    if (depth != encoded_depth || !have_encoded) encoder->encode(depth, encoded);  // static scenes: once
    encoded_depth = depth;
    have_encoded = true;
    std::memcpy(frame.bytes.data(), encoded.bytes.data(), frame.bytes.size());
    if (faults.sub_image_plan) writer->set_plan(faults.sub_image_plan(sequence));
  });
}

int EmulatedKinect::State::submit_iso(usbdevfs_urb* urb) {
  if (urb->endpoint != 0x84 || !claimed[1] || alt1 != 1) return EINVAL;
  std::size_t total = 0;
  for (int i = 0; i < urb->number_of_packets; ++i) {
    if (urb->iso_frame_desc[i].length > kIsoPacketBytes) return EMSGSIZE;
    total += urb->iso_frame_desc[i].length;
  }
  if (total != static_cast<std::size_t>(urb->buffer_length)) return EINVAL;
  if (!stream_started) {
    stream_started = true;
    make_writer();
    iso_next_mf = 0;
    stream_t0 = std::chrono::steady_clock::now();
  }
  // strict_bus_timing: microframes that passed with no URB queued are lost, as on the bus.
  // Otherwise the device waits for a late host (a loaded CI machine is not a real-time host).
  const std::uint64_t now = options.paced ? now_mf() : iso_next_mf;
  if (options.strict_bus_timing && now > iso_next_mf) {
    counters.microframes_without_urb += now - iso_next_mf;
    if (getenv("KINECT2_EMU_DEBUG"))
      std::fprintf(stderr, "gap of %llu microframes at %llu (iso queued %zu, ready %zu, writable %d)\n",
                   static_cast<unsigned long long>(now - iso_next_mf), static_cast<unsigned long long>(now), iso.size(),
                   ready.size(), writable);
    std::vector<std::uint8_t> sink(kIsoPacketBytes);
    writer->skip_packets(now - iso_next_mf, sink);
    iso_next_mf = now;
  }
  iso_next_mf += static_cast<std::uint64_t>(urb->number_of_packets);
  iso.push_back({urb, iso_next_mf, 0});
  fill_iso(urb);
  return 0;
}

// The URB's packets, generated now (in schedule order) and written into libusb's buffer.
void EmulatedKinect::State::fill_iso(usbdevfs_urb* urb) {
  auto* base = static_cast<std::uint8_t*>(urb->buffer);
  std::size_t offset = 0;
  urb->error_count = 0;
  const std::uint64_t first_mf = iso_next_mf - static_cast<std::uint64_t>(urb->number_of_packets);
  for (int i = 0; i < urb->number_of_packets; ++i) {
    usbdevfs_iso_packet_desc& d = urb->iso_frame_desc[i];
    std::uint8_t* data = base + offset;
    std::size_t n = writer->next_packet({data, kIsoPacketBytes});
    n = std::min<std::size_t>(n, d.length);
    int status = 0;
    if (faults.packet) faults.packet(first_mf + static_cast<std::uint64_t>(i), n, status, data);
    d.actual_length = static_cast<unsigned>(std::min<std::size_t>(n, d.length));
    d.status = static_cast<unsigned>(status);
    if (status != 0) ++urb->error_count;
    urb->actual_length += static_cast<int>(d.actual_length);
    offset += d.length;
    ++counters.iso_packets;
  }
  urb->start_frame = static_cast<int>(first_mf / kIsoPacketsPerMs);
  if (faults.iso_urb_status) iso.back().status = faults.iso_urb_status(iso_urb_index);
  ++iso_urb_index;
  ++counters.iso_urbs;
}

void EmulatedKinect::State::reap(UMockdevIoctlClient* client) {
  PendingUrb p;
  bool have = false;
  if (!ready.empty()) {
    p = ready.front();
    ready.pop_front();
    have = true;
  } else if (!iso.empty() && (gone || iso.front().ready_mf <= now_mf())) {
    p = iso.front();
    iso.pop_front();
    have = true;
  } else if (gone && !bulk_in.empty()) {
    p = bulk_in.front();
    bulk_in.pop_front();
    have = true;
  }
  if (!have) {
    if (!gone) make_busy();
    return umockdev_ioctl_client_complete(client, -1, gone ? ENODEV : EAGAIN);
  }
  p.urb->status = gone ? -ESHUTDOWN : p.status;
  if (gone) p.urb->actual_length = 0;
  *client_pointer<usbdevfs_urb*>(client) = p.urb;
  umockdev_ioctl_client_complete(client, 0, 0);
}

void EmulatedKinect::State::discard(UMockdevIoctlClient* client, void* urb) {
  for (auto* queue : {&iso, &bulk_in}) {
    for (auto it = queue->begin(); it != queue->end(); ++it) {
      if (it->urb != urb) continue;
      PendingUrb p = *it;
      queue->erase(it);
      p.status = -ENOENT;
      p.urb->actual_length = 0;
      ready.push_back(p);
      make_ready();
      return umockdev_ioctl_client_complete(client, 0, 0);
    }
  }
  umockdev_ioctl_client_complete(client, -1, EINVAL);
}

EmulatedKinect::EmulatedKinect(DeviceOptions options, Scene scene)
    : options_(std::move(options)), state_(std::make_unique<State>()) {
  state_->options = options_;
  state_->scene = std::move(scene);
  // The forward model's tables and the first frame now, so that the stream starts on time.
  state_->encoder = std::make_unique<RawFrameEncoder>(options_.tables);
  state_->depth.assign(kPixels, 0);
  state_->scene(0, 0.0, state_->depth);
  state_->encoder->encode(state_->depth, state_->encoded);
  state_->encoded_depth = state_->depth;
  state_->have_encoded = true;
  if (options_.scene_thread) {
    state_->scene_latest = state_->encoded;
    state_->scene_worker = std::thread([s = state_.get()] { s->run_scene_thread(); });
  }
  state_->testbed = umockdev_testbed_new();
  add_device();
}

// Render and encode the scene for the stream's current frame, 30 times a second at most (less
// when a frame takes longer), publishing each finished frame.
void EmulatedKinect::State::run_scene_thread() {
  if (kinect2_emulator_thread_started) kinect2_emulator_thread_started();
  std::vector<std::uint16_t> image(kPixels, 0), last = encoded_depth;
  RawFrame work;
  auto next = std::chrono::steady_clock::now();
  while (!stop_scene.load()) {
    const std::uint32_t sequence = stream_sequence.load();
    scene(sequence, sequence / 30.0, image);
    if (image != last) {
      encoder->encode(image, work);
      std::lock_guard lock(scene_mutex);
      std::swap(scene_latest, work);
      last = image;
    }
    next += std::chrono::microseconds(33'333);
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;
    std::this_thread::sleep_until(next);
  }
}

EmulatedKinect::~EmulatedKinect() {
  state_->stop_scene = true;
  if (state_->scene_worker.joinable()) state_->scene_worker.join();
  remove_device();
  g_object_unref(state_->testbed);
}

void EmulatedKinect::add_device() {
  State& s = *state_;
  char devnum[8], devname[64], product[32];
  std::snprintf(devnum, sizeof devnum, "%03d", s.devnum);
  std::snprintf(devname, sizeof devname, "/dev/bus/usb/001/%03d", s.devnum);
  std::snprintf(product, sizeof product, "45e/%x/100", options_.product_id);
  s.devnode = devname;
  s.handler = umockdev_ioctl_base_new();
  g_signal_connect(s.handler, "handle-ioctl", G_CALLBACK(on_ioctl), &s);
  GError* error = nullptr;
  if (!umockdev_testbed_attach_ioctl(s.testbed, devname, s.handler, &error))
    throw std::runtime_error(std::string("umockdev attach_ioctl: ") + (error ? error->message : "?"));
  const std::string speed = std::to_string(options_.speed_mbps) + "\n";
  const std::string dn = std::to_string(s.devnum) + "\n";
  char pid[16];
  std::snprintf(pid, sizeof pid, "%04x\n", options_.product_id);
  const std::string name = "usb1/1-" + std::to_string(s.devnum - 1);
  gchar* syspath = umockdev_testbed_add_device(
      s.testbed, "usb", name.c_str(), nullptr, "busnum", "1\n", "devnum", dn.c_str(), "speed", speed.c_str(),
      "bConfigurationValue", "1\n", "idVendor", "045e\n", "idProduct", pid, "version", " 3.00\n", "dev",
      ("189:" + std::to_string(s.devnum - 1) + "\n").c_str(), nullptr, "DEVNAME", devname, "DEVTYPE", "usb_device",
      "BUSNUM", "001", "DEVNUM", devnum, "DRIVER", "usb", "PRODUCT", product, nullptr);
  s.syspath = syspath;
  g_free(syspath);
  auto d = descriptors(options_);
  umockdev_testbed_set_attribute_binary(s.testbed, s.syspath.c_str(), "descriptors", d.data(),
                                        static_cast<gint>(d.size()));
  // The node: a pty slave, so that closing the master at unplug reports POLLERR to libusb.
  gchar* root = umockdev_testbed_get_root_dir(s.testbed);
  const std::filesystem::path node = std::filesystem::path(root) / ("dev/bus/usb/001/" + std::string(devnum));
  g_free(root);
  std::filesystem::create_directories(node.parent_path());
  s.pty_master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  grantpt(s.pty_master);
  unlockpt(s.pty_master);
  s.pty_slave = open(ptsname(s.pty_master), O_RDWR | O_NOCTTY | O_NONBLOCK);
  termios raw{};
  tcgetattr(s.pty_slave, &raw);
  cfmakeraw(&raw);
  tcsetattr(s.pty_slave, TCSANOW, &raw);
  s.writable = true;
  std::filesystem::remove(node);
  std::filesystem::create_symlink(ptsname(s.pty_master), node);
  s.stop_ticker = false;
  s.ticker = std::thread([&s] {
    if (kinect2_emulator_thread_started) kinect2_emulator_thread_started();
    while (true) {
      {
        std::lock_guard lock(s.mutex);
        if (s.stop_ticker) return;
      }
      s.tick();
      std::this_thread::sleep_for(std::chrono::microseconds(250));
    }
  });
  s.gone = false;
  s.claimed[0] = s.claimed[1] = false;
  s.alt1 = 0;
  s.stream_started = false;
  umockdev_testbed_uevent(s.testbed, s.syspath.c_str(), "add");
}

void EmulatedKinect::remove_device() {
  State& s = *state_;
  if (s.syspath.empty()) return;
  {
    std::lock_guard lock(s.mutex);
    s.gone = true;
    s.stop_ticker = true;
    // Hang up: libusb sees POLLERR and runs its disconnect path.
    if (s.pty_master >= 0) close(s.pty_master);
    if (s.pty_slave >= 0) close(s.pty_slave);
    s.pty_master = s.pty_slave = -1;
  }
  if (s.ticker.joinable()) s.ticker.join();
  umockdev_testbed_uevent(s.testbed, s.syspath.c_str(), "remove");
  umockdev_testbed_detach_ioctl(s.testbed, s.devnode.c_str(), nullptr);
  umockdev_testbed_remove_device(s.testbed, s.syspath.c_str());
  g_object_unref(s.handler);
  s.handler = nullptr;
  s.syspath.clear();
}

void EmulatedKinect::set_faults(Faults faults) {
  std::lock_guard lock(state_->mutex);
  state_->faults = std::move(faults);
}

void EmulatedKinect::unplug() { remove_device(); }

void EmulatedKinect::replug() {
  {
    std::lock_guard lock(state_->mutex);
    state_->ready.clear();
    state_->bulk_in.clear();
    state_->iso.clear();
    state_->bulk_out_data.clear();
    state_->status_polls = 0;
  }
  ++state_->devnum;
  add_device();
}

std::vector<CommandSeen> EmulatedKinect::commands() const {
  std::lock_guard lock(state_->mutex);
  return state_->commands;
}
std::vector<ControlSeen> EmulatedKinect::controls() const {
  std::lock_guard lock(state_->mutex);
  return state_->controls;
}
std::vector<std::pair<int, int>> EmulatedKinect::alt_settings() const {
  std::lock_guard lock(state_->mutex);
  return state_->alts;
}
EmulatorCounters EmulatedKinect::counters() const {
  std::lock_guard lock(state_->mutex);
  return state_->counters;
}

}  // namespace kiosk::hal::kinect2::emulator
