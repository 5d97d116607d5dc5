# The include graph between top-level folders runs one way (tools/include_graph): an arrow from
# runtime/ to hal/, firmware/ or tools/, or from hal/ to firmware/, fails the suite.
if(NOT KIOSK_FUZZ)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME include_graph COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/include_graph/include_graph.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(include_graph PROPERTIES LABELS unit)
endif()
