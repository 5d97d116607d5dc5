# Content updates end to end on the default content (build/data): installs and refusals,
# 200 SIGKILLs during install, libfiu I/O faults, the installer's memory peak on a 64 MB bundle, a fleet pulling from a real nginx, and the
# hot swap in guide-appliance (a bundle arriving mid-visit, taken at the next attract state).
if(TARGET default_motion AND TARGET default_map)
  kiosk_add_test(update_install_test SOURCES install_test.cpp LIBS kiosk_update kiosk_blob LABELS integration)
  kiosk_add_test(update_kill_test SOURCES kill_test.cpp LIBS kiosk_update kiosk_blob LABELS integration)
  kiosk_add_test(update_faults_test SOURCES faults_test.cpp LIBS kiosk_update kiosk_blob LABELS integration)
  kiosk_add_test(update_bundle_tool_test SOURCES bundle_tool_test.cpp LIBS kiosk_update kiosk_blob LABELS integration)
  kiosk_add_test(update_swap_test SOURCES swap_test.cpp LIBS kiosk_update kiosk_blob LABELS integration)
  kiosk_add_test(update_http_pull_test SOURCES http_pull_test.cpp LIBS kiosk_update kiosk_blob LABELS integration)
  kiosk_add_test(update_appliance_test SOURCES appliance_update_test.cpp LIBS kiosk_update kiosk_blob LABELS integration)
  kiosk_add_test(update_fleet_test SOURCES fleet_test.cpp LIBS kiosk_update kiosk_blob LABELS integration)
  kiosk_add_test(update_installer_memory_test SOURCES installer_memory_test.cpp LIBS kiosk_update kiosk_blob
    LABELS integration)
  kiosk_add_test(update_hot_swap_test SOURCES hot_swap_test.cpp
    LIBS kiosk_update kiosk_blob nlohmann_json::nlohmann_json LABELS integration)
  foreach(t update_installer_memory_test update_http_pull_test update_swap_test update_bundle_tool_test update_install_test update_kill_test update_faults_test update_fleet_test)
    add_dependencies(${t} kiosk-update bundle default_motion default_map)
  endforeach()
  foreach(t update_appliance_test update_hot_swap_test)
    if(TARGET ${t})
      add_dependencies(${t} guide-appliance default_motion default_map)
      set_tests_properties(${t} PROPERTIES ENVIRONMENT "LP_NUM_THREADS=1")
    endif()
  endforeach()
endif()
