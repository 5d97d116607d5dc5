# kinect2-probe: list / info / record / replay / synth for the Kinect v2 (README.md).
kiosk_add_program(kinect2-probe SOURCES main.cpp probe_device.cpp probe_replay.cpp
  LIBS kiosk_cli kiosk_hal_kinect2 kiosk_hal_sim kiosk_tracking nlohmann_json::nlohmann_json)
