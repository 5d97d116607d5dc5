// Runs before main in each Kinect v2 integration test binary: libusb's ioctls must reach the
// emulator, so the test re-executes itself under umockdev-wrapper when the preload is missing.
#include "emulated_kinect.hpp"

namespace {
__attribute__((constructor)) void under_umockdev(int, char** argv, char**) {
  kiosk::hal::kinect2::emulator::ensure_umockdev_preload(argv);
}
}  // namespace
