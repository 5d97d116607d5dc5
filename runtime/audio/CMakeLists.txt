# kiosk_audio: audio DSP with no device behind it: the acoustic echo canceller (speexdsp) that
# takes the guide's own voice out of the microphone signal, with the playback as reference.
pkg_check_modules(SPEEXDSP REQUIRED IMPORTED_TARGET speexdsp)
add_library(kiosk_audio echo_canceller.cpp resampler.cpp)
target_link_libraries(kiosk_audio PUBLIC kiosk_core PRIVATE PkgConfig::SPEEXDSP)
