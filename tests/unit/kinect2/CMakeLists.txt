# Unit tests of hal/kinect2's pure parts: the command codec and transaction (with a fake bulk
# pipe), frame assembly from synthetic iso streams, decoding frames encoded from known scenes,
# the record file.
kiosk_add_test(kinect2_unit_test
  SOURCES command_codec_test.cpp command_channel_test.cpp frame_assembler_test.cpp depth_decoder_test.cpp
          depth_decoder_reference_test.cpp
          record_file_test.cpp
  LIBS kiosk_hal_kinect2_core kiosk_hal_sim)
