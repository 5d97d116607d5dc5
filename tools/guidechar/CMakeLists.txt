# guidechar: the project's default character, generated from code as a skinned .glb (VRM 1.0),
# license-clean. kiosk_guidechar is its library (tests make VRM 0.x / 1.0 / plain files with it).
find_package(TinyGLTF REQUIRED)
add_library(kiosk_guidechar guide_model.cpp write_glb.cpp)
target_include_directories(kiosk_guidechar PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(kiosk_guidechar PUBLIC kiosk_core Eigen3::Eigen TinyGLTF::TinyGLTF PRIVATE kiosk_options)
kiosk_add_program(guidechar SOURCES main.cpp LIBS kiosk_guidechar kiosk_cli)
