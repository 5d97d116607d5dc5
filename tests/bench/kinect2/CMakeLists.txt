# Kinect v2 benchmarks: decoding one 512 x 424 frame (filters off, both filters), assembling a
# frame from its iso packets, and the whole driver at 30 fps over 300 frames of the emulated
# sensor (umockdev, through the real libusb): its CPU share of one core.
kiosk_add_bench(kinect2 SOURCES kinect2_bench.cpp
  LIBS kiosk_hal_kinect2 kiosk_kinect2_emulator kiosk_hal_sim GTest::gtest)
