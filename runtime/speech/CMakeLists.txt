# kiosk_speech: recognising a destination from speech (pocketsphinx + a JSGF grammar generated
# from the map) and rejection of out-of-grammar speech. The thread that feeds it from a
# microphone is firmware's (firmware/workers/speech_worker); the guide's own voice is not here.
add_library(kiosk_speech speech_text.cpp grammar_words.cpp grammar.cpp destination_speech.cpp rejection.cpp
  answer.cpp candidates.cpp playback_activity.cpp recognizer.cpp
  sphinx_decoder.cpp)
# Debian's sphinxbase.pc names /usr/include/sphinxbase, which does not exist (the headers are in
# /usr/include/x86_64-linux-gnu/sphinxbase), so PkgConfig::POCKETSPHINX fails at generate time:
# take the folders that exist, as system headers (theirs warn under -Werror).
set(speech_ps_includes)
foreach(dir ${POCKETSPHINX_INCLUDE_DIRS})
  if(EXISTS ${dir})
    list(APPEND speech_ps_includes ${dir})
  endif()
endforeach()
target_include_directories(kiosk_speech SYSTEM PRIVATE ${speech_ps_includes})
target_link_libraries(kiosk_speech PUBLIC kiosk_map kiosk_core Threads::Threads PRIVATE ${POCKETSPHINX_LINK_LIBRARIES})
