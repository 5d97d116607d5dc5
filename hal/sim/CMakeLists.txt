# kiosk_hal_sim: the simulated board's backends (input lines, output lines, depth camera,
# microphone, speaker), all played from a scenario file (README.md).
add_library(kiosk_hal_sim scenario.cpp sim_input_lines.cpp body_model.cpp
            sim_depth_source.cpp gaussian_table.cpp sim_audio.cpp sim_output_lines.cpp)
# Users include "hal/sim/scenario.hpp", "hal/sim/sim_depth_source.hpp", ...
target_link_libraries(kiosk_hal_sim PUBLIC kiosk_hal kiosk_core kiosk_tracking Eigen3::Eigen PRIVATE kiosk_config)
