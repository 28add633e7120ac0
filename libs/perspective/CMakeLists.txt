# Perspective engine (thesis ch. 4): workspace grid, virtual states, Mightability Maps, least efforts.
file(GLOB PERSPECTIVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
manava_library(perspective
  SOURCES ${PERSPECTIVE_SOURCES}
  PUBLIC_DEPS manava::world manava::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)

# These tests call fmt themselves; perspective links it privately (matters with BUILD_SHARED_LIBS).
manava_test(perspective_test
  SOURCES test/grid_test.cpp test/effort_test.cpp test/engine_test.cpp test/params_test.cpp test/huge_object_test.cpp
  DEPS manava::perspective fmt::fmt)
manava_test(perspective_scenario_test
  SOURCES test/scenario_test.cpp
  DEPS manava::perspective
  LABELS scenario)
manava_test(perspective_defects_test
  SOURCES test/defects_test.cpp
  DEPS manava::perspective fmt::fmt
  LABELS scenario)
manava_test(perspective_accuracy_test
  SOURCES test/accuracy_test.cpp
  DEPS manava::perspective)
manava_test(perspective_api_test
  SOURCES test/api_test.cpp
  DEPS manava::perspective)
manava_test(perspective_incremental_test
  SOURCES test/incremental_test.cpp
  DEPS manava::perspective
  LABELS slow)
manava_test(perspective_quirks_test
  SOURCES test/quirks_test.cpp
  DEPS manava::perspective)
manava_test(perspective_defects2_test
  SOURCES test/defects2_test.cpp
  DEPS manava::perspective
  LABELS scenario)
