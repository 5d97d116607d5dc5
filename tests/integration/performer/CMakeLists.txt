kiosk_add_test(performer_default_set_test SOURCES default_set_test.cpp
               LIBS kiosk_dataset kiosk_core nlohmann_json::nlohmann_json LABELS integration)
kiosk_add_test(performer_real_datasets_test SOURCES real_datasets_test.cpp
               LIBS kiosk_dataset kiosk_core nlohmann_json::nlohmann_json LABELS integration)
if(TARGET performer_default_set_test)
  add_dependencies(performer_default_set_test performer)
  add_dependencies(performer_real_datasets_test performer)
endif()
kiosk_add_test(performer_seed_sweep_test SOURCES seed_sweep_test.cpp
               LIBS kiosk_core nlohmann_json::nlohmann_json LABELS integration)
if(TARGET performer_seed_sweep_test)
  add_dependencies(performer_seed_sweep_test performer)
endif()
