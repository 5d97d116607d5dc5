# On-site projector calibration (firmware/calibration/, runtime/render/registration.*,
# runtime/map/registration_names.*): the file's round trip and refusals, a save killed before its
# rename, the session's buttons and steps, the homography through four marks, board.toml's keys.
kiosk_add_test(calibration_test
  SOURCES calibration_file_test.cpp calibration_session_test.cpp registration_test.cpp calibration_board_test.cpp
  LIBS kiosk_firmware)
