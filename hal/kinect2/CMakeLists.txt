# kiosk_hal_kinect2_core: the pure parts of the Kinect v2 driver (command codec and transaction,
# frame assembly, depth decoding, the forward model, the record file), no I/O besides files;
# unit-tested and fuzzed. kiosk_hal_kinect2: the libusb-1.0 side and the hal::DepthSource.
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)

add_library(kiosk_hal_kinect2_core command_codec.cpp command_channel.cpp frame_assembler.cpp pixel_layout.cpp
            depth_decoder.cpp raw_frame_encoder.cpp record_file.cpp)
target_include_directories(kiosk_hal_kinect2_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/hal/include)
target_link_libraries(kiosk_hal_kinect2_core PUBLIC kiosk_core kiosk_tracking PRIVATE PkgConfig::XXHASH kiosk_options)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/kinect2_depth_source.cpp)
  add_library(kiosk_hal_kinect2 usb_device.cpp iso_stream.cpp kinect2_depth_source.cpp)
  target_include_directories(kiosk_hal_kinect2 PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/hal/include)
  target_link_libraries(kiosk_hal_kinect2 PUBLIC kiosk_hal_kinect2_core Threads::Threads PkgConfig::LIBUSB PRIVATE kiosk_options)
endif()
# The per-pixel decode loops: vectorised at -O3; sqrt inlined without errno.
set_source_files_properties(depth_decoder.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
