// list, info, record: the commands that talk to a sensor.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "hal/kinect2/frame_assembler.hpp"
#include "hal/kinect2/iso_stream.hpp"
#include "hal/kinect2/record_file.hpp"
#include "hal/kinect2/usb_device.hpp"
#include "probe.hpp"

#include "cli/output.hpp"

namespace kiosk::tools::kinect2_probe {

using namespace hal::kinect2;

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "%s\n", message.c_str());
  return 1;
}

std::string hex4(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "%04x", v);
  return b;
}

nlohmann::json p0_summary(const P0Tables& p0) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& t : p0.table) {
    unsigned lo = 65535, hi = 0;
    double sum = 0;
    for (std::uint16_t v : t) {
      lo = std::min<unsigned>(lo, v);
      hi = std::max<unsigned>(hi, v);
      sum += v;
    }
    out.push_back({{"min", lo}, {"max", hi}, {"mean", t.empty() ? 0.0 : sum / static_cast<double>(t.size())}});
  }
  return out;
}

std::int64_t mono_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

int list_sensors(const Options&) {
  auto context = UsbContext::create();
  if (!context) return fail(context.error().message);
  auto sensors = hal::kinect2::list_sensors(**context);
  if (!sensors) return fail(sensors.error().message);
  if (sensors->empty()) std::printf("no Kinect v2 sensor found\n");
  for (const SensorInfo& s : *sensors) {
    std::string firmware = "?";
    if (s.usb3()) {
      auto sensor = UsbSensor::open(**context, s.serial);
      if (sensor) {
        auto fw = (*sensor)->read_firmware();
        firmware = fw ? fw->main().text() : "(" + fw.error().message + ")";
      } else {
        firmware = "(" + sensor.error().message + ")";
      }
    } else {
      firmware = "(not read: not on a USB 3 port)";
    }
    std::printf("%s  045e:%s  firmware %s  %s  bus %s\n", s.serial.empty() ? "(no serial)" : s.serial.c_str(),
                hex4(s.product_id).c_str(), firmware.c_str(), s.speed_name.c_str(), s.bus_path.c_str());
  }
  return 0;
}

int info(const Options& o) {
  auto context = UsbContext::create();
  if (!context) return fail(context.error().message);
  auto sensor = UsbSensor::open(**context, o.serial);
  if (!sensor) return fail(sensor.error().message);
  auto tables = (*sensor)->start();
  if (!tables) return fail(tables.error().message);
  const DepthCameraParams& p = tables->params;
  nlohmann::json j = {{"serial", tables->serial},
                      {"usb_serial", (*sensor)->info().serial},
                      {"product_id", hex4((*sensor)->info().product_id)},
                      {"usb_speed", (*sensor)->info().speed_name},
                      {"bus_path", (*sensor)->info().bus_path},
                      {"firmware", tables->firmware.main().text()},
                      {"depth_intrinsics", {{"fx", p.fx}, {"fy", p.fy}, {"cx", p.cx}, {"cy", p.cy}}},
                      {"distortion", {{"k1", p.k1}, {"k2", p.k2}, {"k3", p.k3}, {"p1", p.p1}, {"p2", p.p2}}},
                      {"p0_tables", p0_summary(tables->p0)}};
  nlohmann::json records = nlohmann::json::array();
  for (const FirmwareVersion& v : tables->firmware.records) records.push_back(v.text());
  j["firmware_records"] = records;
  if (o.json) {
    if (Status s = cli::write_output(*o.json, j.dump(2)); !s) return fail(s.error().message);
  } else {
    std::printf("serial %s (USB %s), 045e:%s, %s, bus %s\n", tables->serial.c_str(), (*sensor)->info().serial.c_str(),
                hex4((*sensor)->info().product_id).c_str(), (*sensor)->info().speed_name.c_str(),
                (*sensor)->info().bus_path.c_str());
    std::printf("firmware %s (records: %s)\n", tables->firmware.main().text().c_str(), records.dump().c_str());
    std::printf("depth intrinsics fx %.2f fy %.2f cx %.2f cy %.2f; k1 %.4f k2 %.4f k3 %.4f p1 %.4f p2 %.4f\n", p.fx,
                p.fy, p.cx, p.cy, p.k1, p.k2, p.k3, p.p1, p.p2);
    std::printf("P0 tables: %s\n", j["p0_tables"].dump().c_str());
  }
  return 0;
}

int record(const Options& o) {
  auto context = UsbContext::create();
  if (!context) return fail(context.error().message);
  auto sensor = UsbSensor::open(**context, o.serial);
  if (!sensor) return fail(sensor.error().message);
  RecordedResponses responses;
  auto tables = (*sensor)->start(&responses);
  if (!tables) return fail(tables.error().message);
  const std::map<std::string, std::string> info_lines = {{"serial", tables->serial},
                                                         {"firmware", tables->firmware.main().text()},
                                                         {"usb_speed", (*sensor)->info().speed_name},
                                                         {"bus_path", (*sensor)->info().bus_path},
                                                         {"packet_capacity", std::to_string(kIsoPacketBytes)},
                                                         {"seconds", std::to_string(o.seconds)}};
  auto writer = RecordWriter::create(o.file, info_lines, responses);
  if (!writer) return fail(writer.error().message);
  std::mutex mutex;
  Status write_status;
  FrameAssembler assembler;
  RawFrame spare;
  auto sink = [&](std::span<const std::uint8_t> data, bool ok) {
    std::lock_guard lock(mutex);
    if (write_status) write_status = writer->append_packet(mono_ns(), ok, data);
    if (assembler.push_packet(data, ok)) assembler.exchange(spare);
  };
  auto iso = IsoStream::create((*context)->get(), (*sensor)->handle(), {}, sink, (*sensor)->name());
  if (!iso) return fail(iso.error().message);
  if (auto s = (*iso)->start(); !s) return fail(s.error().message);
  std::this_thread::sleep_for(std::chrono::duration<double>(o.seconds));
  (*iso)->cancel_all(std::chrono::milliseconds(1500));
  sensor->reset();
  (*iso)->stop_events();
  std::lock_guard lock(mutex);
  if (!write_status) return fail(write_status.error().message);
  if (auto s = writer->finish(); !s) return fail(s.error().message);
  const AssemblerCounters& c = assembler.counters();
  std::printf("%s: %llu packets, %llu frames complete, %llu incomplete, %llu packets with a bad status\n",
              o.file.c_str(), static_cast<unsigned long long>(writer->packets()),
              static_cast<unsigned long long>(c.frames_complete), static_cast<unsigned long long>(c.frames_incomplete),
              static_cast<unsigned long long>(c.packets_bad_status));
  return 0;
}

}  // namespace kiosk::tools::kinect2_probe
