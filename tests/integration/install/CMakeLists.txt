# `cmake --install` into a scratch prefix, and with DESTDIR: the programs, the default content,
# the boards and the systemd unit land where guide-appliance looks, and the installed program
# passes --check-config on the installed board with no other path given.
kiosk_add_test(install_test SOURCES install_test.cpp LABELS integration)
if(TARGET install_test)
  target_compile_definitions(install_test PRIVATE KIOSK_CMAKE_COMMAND="${CMAKE_COMMAND}")
  add_dependencies(install_test guide-appliance kiosk-update blobtool default_motion default_map default_character)
endif()
