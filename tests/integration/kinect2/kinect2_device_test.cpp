// The emulated Kinect v2 through the real libusb: enumeration (every product id, the adapter
// hub skipped), serial selection, the USB 2 refusal, the open and start sequences and every
// command the driver sends, a wrong firmware answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "emulator_fixture.hpp"
#include "hal/kinect2/usb_device.hpp"

namespace kiosk::hal::kinect2 {
namespace {

TEST(Kinect2Device, ListsTheSensorWithEveryProductId) {
  for (std::uint16_t pid : {0x02D8, 0x02C4, 0x02D9}) {
    emulator::DeviceOptions o;
    o.product_id = pid;
    auto kinect = test::make_kinect(o);
    auto context = UsbContext::create();
    ASSERT_TRUE(context) << context.error().message;
    auto sensors = list_sensors(**context);
    ASSERT_TRUE(sensors) << sensors.error().message;
    ASSERT_EQ(sensors->size(), 1u) << std::hex << pid;
    EXPECT_EQ((*sensors)[0].serial, "057120633647");
    EXPECT_EQ((*sensors)[0].product_id, pid);
    EXPECT_EQ((*sensors)[0].speed_mbps, 5000);
    EXPECT_EQ((*sensors)[0].bus_path, "1-1");
  }
}

TEST(Kinect2Device, AdapterHubWithoutDepthInterfaceIsNoSensor) {
  emulator::DeviceOptions o;
  o.product_id = 0x02D9;
  o.has_depth_interface = false;
  auto kinect = test::make_kinect(o);
  auto context = UsbContext::create();
  ASSERT_TRUE(context);
  auto sensors = list_sensors(**context);
  ASSERT_TRUE(sensors);
  EXPECT_TRUE(sensors->empty());
  auto open = UsbSensor::open(**context, "");
  ASSERT_FALSE(open);
  EXPECT_NE(open.error().message.find("no Kinect v2 sensor found"), std::string::npos);
}

TEST(Kinect2Device, UsbTwoPortIsRefusedNamingTheSpeed) {
  emulator::DeviceOptions o;
  o.speed_mbps = 480;
  auto kinect = test::make_kinect(o);
  auto source = Kinect2DepthSource::open({});
  ASSERT_FALSE(source);
  EXPECT_NE(source.error().message.find("high speed (480 Mb/s)"), std::string::npos) << source.error().message;
  EXPECT_NE(source.error().message.find("USB 3"), std::string::npos);
  EXPECT_TRUE(kinect->commands().empty());
}

TEST(Kinect2Device, PicksBySerialAndNamesWhatItFound) {
  auto kinect = test::make_kinect();
  Kinect2Settings s;
  s.serial = "999999999999";
  auto wrong = Kinect2DepthSource::open(s);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().message.find("no sensor with serial 999999999999 (found: 057120633647)"), std::string::npos)
      << wrong.error().message;
  s.serial = "057120633647";
  auto right = Kinect2DepthSource::open(s);
  ASSERT_TRUE(right) << right.error().message;
  EXPECT_EQ((*right)->tables().serial, "057120633647");
}

TEST(Kinect2Device, OpenAndStartSequencesAndEveryCommand) {
  auto kinect = test::make_kinect();
  auto source = Kinect2DepthSource::open({});
  ASSERT_TRUE(source) << source.error().message;
  const DeviceTables& want = kinect->options().tables;
  const DeviceTables& got = (*source)->tables();
  EXPECT_EQ(got.firmware.main().text(), "4.0.3917.0");
  EXPECT_EQ(got.params.fx, want.params.fx);
  EXPECT_EQ(got.params.k2, want.params.k2);
  EXPECT_EQ(got.p0.table[2], want.p0.table[2]);
  EXPECT_EQ((*source)->intrinsics().cx_px, want.params.cx);

  const auto controls = kinect->controls();
  auto has = [&](std::uint8_t type, std::uint8_t req, std::uint16_t value, std::uint16_t index) {
    return std::any_of(controls.begin(), controls.end(), [&](const emulator::ControlSeen& c) {
      return c.request_type == type && c.request == req && c.value == value && c.index == index;
    });
  };
  EXPECT_TRUE(has(0x00, 0x31, 40, 0)) << "SET_ISOCH_DELAY(40)";
  EXPECT_TRUE(has(0x00, 0x03, 48, 0)) << "U1_ENABLE";
  EXPECT_TRUE(has(0x00, 0x03, 49, 0)) << "U2_ENABLE";
  EXPECT_TRUE(has(0x01, 0x03, 0, 0x0300)) << "FUNCTION_SUSPEND(suspend)";
  EXPECT_TRUE(has(0x01, 0x03, 0, 0x0000)) << "FUNCTION_SUSPEND(resume)";
  const auto alts = kinect->alt_settings();
  ASSERT_GE(alts.size(), 2u);
  EXPECT_EQ(alts.front(), std::make_pair(1, 0));
  EXPECT_EQ(alts.back(), std::make_pair(1, 1));

  std::set<std::uint32_t> ids;
  std::set<std::uint32_t> pages;
  for (const auto& c : kinect->commands()) {
    ids.insert(c.command);
    if (c.command == 0x22) pages.insert(c.params.at(0));
  }
  for (std::uint32_t id : {0x02u, 0x14u, 0x22u, 0x4Bu, 0x16u, 0x09u, 0x2Bu, 0x26u})
    EXPECT_TRUE(ids.count(id)) << std::hex << id;
  EXPECT_EQ(pages, (std::set<std::uint32_t>{1, 2, 3}));
  const auto cmds = kinect->commands();
  const auto init = std::find_if(cmds.begin(), cmds.end(), [](const auto& c) { return c.command == 0x09; });
  const auto polls = std::count_if(cmds.begin(), init, [](const auto& c) { return c.command == 0x16; });
  EXPECT_GE(polls, 2) << "waited for READ_STATUS(0x90000) bit 0 before INIT_STREAMS";

  source->reset();  // stop and close: alt 0, STOP, streaming off
  std::set<std::uint32_t> after;
  for (const auto& c : kinect->commands()) after.insert(c.command);
  EXPECT_TRUE(after.count(0x0A));
  EXPECT_EQ(kinect->alt_settings().back(), std::make_pair(1, 0));
}

TEST(Kinect2Device, WrongFirmwareAnswerFailsNamingTheCommand) {
  auto kinect = test::make_kinect();
  emulator::Faults f;
  f.firmware_answer = std::vector<std::uint8_t>(24, 0x42);
  kinect->set_faults(f);
  auto source = Kinect2DepthSource::open({});
  ASSERT_FALSE(source);
  EXPECT_NE(source.error().message.find("READ_FIRMWARE_VERSIONS"), std::string::npos) << source.error().message;
  f.firmware_answer = std::vector<std::uint8_t>(112, 0);
  kinect->set_faults(f);
  auto zeros = Kinect2DepthSource::open({});
  ASSERT_FALSE(zeros);
  EXPECT_NE(zeros.error().message.find("READ_FIRMWARE_VERSIONS"), std::string::npos) << zeros.error().message;
}

TEST(Kinect2Device, CommandCompletingLateIsRetriedOnceAndNeverCompletingOneNamed) {
  {
    auto kinect = test::make_kinect();
    emulator::Faults f;
    f.never_complete_command = 0x09;
    f.never_complete_times = 1;
    kinect->set_faults(f);
    auto source = Kinect2DepthSource::open({});
    ASSERT_TRUE(source) << source.error().message;
    EXPECT_EQ((*source)->stats().command_retries, 1u);
  }
  {
    auto kinect = test::make_kinect();
    emulator::Faults f;
    f.never_complete_command = 0x09;
    kinect->set_faults(f);
    const auto t0 = std::chrono::steady_clock::now();
    auto source = Kinect2DepthSource::open({});
    ASSERT_FALSE(source);
    EXPECT_NE(source.error().message.find("INIT_STREAMS: no completion within 1000 ms"), std::string::npos)
        << source.error().message;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(6)) << "bounded: two timeouts";
  }
}

}  // namespace
}  // namespace kiosk::hal::kinect2
