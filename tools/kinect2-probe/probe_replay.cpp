// replay and synth: recordings without a sensor.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "hal/kinect2/depth_decoder.hpp"
#include "hal/kinect2/frame_assembler.hpp"
#include "hal/kinect2/raw_frame_encoder.hpp"
#include "hal/kinect2/record_file.hpp"
#include "probe.hpp"

#include "cli/output.hpp"
#include "hal/sim/sim_depth_source.hpp"
#include "tracking/sensor_pose.hpp"
#include "tracking/tracker.hpp"

namespace kiosk::tools::kinect2_probe {

using namespace hal::kinect2;

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "%s\n", message.c_str());
  return 1;
}

tracking::SensorPose pose_of(const Mount& m) {
  return tracking::sensor_pose_from_mount({m.x_m, m.y_m, m.z_m}, m.pitch_down_deg, m.yaw_deg);
}

}  // namespace

int replay(const Options& o) {
  auto rec = read_recording(o.file);
  if (!rec) return fail(rec.error().message);
  auto decoder = DepthDecoder::create(rec->tables, o.decoder);
  if (!decoder) return fail(o.file + ": " + decoder.error().message);
  auto tracker = tracking::Tracker::create({}, decoder->intrinsics(), pose_of(o.mount));
  if (!tracker) return fail(tracker.error().message);
  FrameAssembler assembler(rec->packet_capacity);
  RawFrame frame;
  tracking::DepthImage image;
  image.allocate(decoder->intrinsics());
  nlohmann::json frames = nlohmann::json::array();
  bool have_first = false;
  std::uint32_t first_ticks = 0;
  std::int64_t ticks = 0;
  std::uint32_t last_ticks = 0;
  for (std::size_t i = 0; i < rec->packet_count(); ++i) {
    const PacketView p = rec->packet(i);
    if (!assembler.push_packet(p.data, p.status_ok)) continue;
    assembler.exchange(frame);
    if (!have_first) first_ticks = last_ticks = frame.device_timestamp;
    have_first = true;
    ticks += static_cast<std::int32_t>(frame.device_timestamp - last_ticks);
    last_ticks = frame.device_timestamp;
    const DecodeStats st = decoder->decode(frame, image.depth_mm);
    image.timestamp_ns = ticks * kDeviceTickNs;
    image.sequence = frame.sequence;
    const tracking::VisitorEstimate& e = tracker->update(image.view());
    frames.push_back({{"t_s", static_cast<double>(image.timestamp_ns) / 1e9},
                      {"sequence", frame.sequence},
                      {"valid_pixels", st.valid_pixels},
                      {"people", e.people_seen},
                      {"present", e.present},
                      {"x_m", e.position_world_m.x()},
                      {"z_m", e.position_world_m.z()}});
  }
  (void)first_ticks;
  const AssemblerCounters& c = assembler.counters();
  nlohmann::json summary = {{"file", o.file},
                            {"serial", rec->tables.serial},
                            {"firmware", rec->tables.firmware.main().text()},
                            {"packets", rec->packet_count()},
                            {"frames", c.frames_complete},
                            {"frames_dropped_incomplete", c.frames_incomplete},
                            {"packets_bad_status", c.packets_bad_status},
                            {"sub_images_bad_size", c.sub_images_bad_size},
                            {"footers_bad", c.footers_bad_magic + c.footers_bad_length + c.footers_bad_subsequence}};
  if (o.json) {
    summary["frame_list"] = frames;
    if (Status s = cli::write_output(*o.json, summary.dump(2)); !s) return fail(s.error().message);
    return 0;
  }
  std::printf("%s: serial %s, firmware %s, %zu packets: %llu frames, %llu dropped incomplete, %llu bad packets\n",
              o.file.c_str(), rec->tables.serial.c_str(), rec->tables.firmware.main().text().c_str(),
              rec->packet_count(), static_cast<unsigned long long>(c.frames_complete),
              static_cast<unsigned long long>(c.frames_incomplete),
              static_cast<unsigned long long>(c.packets_bad_status));
  double next_line_s = 0;
  for (const auto& f : frames) {
    if (f["t_s"].get<double>() + 1e-9 < next_line_s) continue;
    next_line_s = f["t_s"].get<double>() + 1.0;
    std::printf("t %6.2f s  frame %-6u people %d  %s  x %.2f m  z %.2f m\n", f["t_s"].get<double>(),
                f["sequence"].get<unsigned>(), f["people"].get<int>(), f["present"].get<bool>() ? "present" : "absent ",
                f["x_m"].get<double>(), f["z_m"].get<double>());
  }
  return 0;
}

int synth(const Options& o) {
  DeviceTables tables = make_synthetic_tables(1, "000000000001");
  if (o.flat_p0)
    for (auto& t : tables.p0.table) std::fill(t.begin(), t.end(), 0);
  hal::sim::Scenario s;
  s.source_name = "kinect2-probe synth";
  s.name = "a visitor walks up";
  hal::sim::Person p;
  p.name = "visitor";
  p.path = {{0.0, {0.6f, 3.4f}}, {o.seconds * 0.6, {0.6f, 1.0f}}, {o.seconds, {0.6f, 1.0f}}};
  s.people = {p};
  hal::sim::SimDepthSettings settings;
  auto source = hal::sim::SimDepthSource::create(
      s, {kWidth, kHeight, tables.params.fx, tables.params.fy, tables.params.cx, tables.params.cy}, pose_of(o.mount),
      settings);
  if (!source) return fail(source.error().message);
  const RecordedResponses responses = {encode_firmware_versions(tables.firmware), encode_serial_page(tables.serial),
                                       encode_depth_params(tables.params), encode_p0_tables(tables.p0)};
  auto writer = RecordWriter::create(
      o.file, {{"serial", tables.serial}, {"synthetic", "yes"}, {"packet_capacity", std::to_string(kIsoPacketBytes)}},
      responses);
  if (!writer) return fail(writer.error().message);
  const RawFrameEncoder encoder(tables);
  std::vector<std::uint16_t> depth(kPixels);
  IsoStreamWriter stream([&](std::uint32_t sequence, RawFrame& frame) {
    (*source)->render(sequence / 30.0, sequence, depth);
    encoder.encode(depth, frame);
  });
  std::vector<std::uint8_t> packet(kIsoPacketBytes);
  const auto microframes = static_cast<std::uint64_t>(o.seconds * 8000.0);
  for (std::uint64_t m = 0; m < microframes; ++m) {
    const std::size_t n = stream.next_packet(packet);
    if (auto st = writer->append_packet(static_cast<std::int64_t>(m) * 125'000, true, {packet.data(), n}); !st)
      return fail(st.error().message);
  }
  if (auto st = writer->finish(); !st) return fail(st.error().message);
  std::printf("%s: %llu packets, %u frames of the synthetic sensor\n", o.file.c_str(),
              static_cast<unsigned long long>(writer->packets()), stream.frames_started());
  return 0;
}

}  // namespace kiosk::tools::kinect2_probe
