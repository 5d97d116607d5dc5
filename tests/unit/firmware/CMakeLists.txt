# Unit tests of the appliance's logic: the guide state machine, the button panel, the fixed-period loop, the
# board config reader, the stage timer and READY=1's gate (firmware/); the counting operator new
# on its own.
kiosk_add_test(firmware_test
  SOURCES state_machine_test.cpp tick_loop_test.cpp board_config_test.cpp stage_timer_test.cpp
          board_gpio_v4l2_config_test.cpp ready_gate_test.cpp board_update_config_test.cpp button_panel_test.cpp
  LIBS kiosk_firmware)
kiosk_add_test(alloc_counter_test SOURCES alloc_counter_test.cpp LIBS kiosk_alloc_counter Threads::Threads)
# The appliance as a service (firmware/service/): the event log's records, sinks, queue and the
# Guide's events as lines (posting counted by the counting operator new), STATUS= on a change.
kiosk_add_test(service_log_test SOURCES service_log_test.cpp $<TARGET_OBJECTS:kiosk_alloc_counter> LIBS kiosk_firmware)
# What a spoken answer refers to (issue 24): the screen it was said to, not the guide's own echo.
kiosk_add_test(speech_answer_gate_test SOURCES speech_answer_gate_test.cpp LIBS kiosk_firmware)
