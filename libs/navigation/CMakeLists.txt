# Socially-aware navigation (thesis ch. 6.1–6.3): structure, rules, planner, simulator, metrics.
file(GLOB MANAVA_NAV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
manava_library(navigation
  SOURCES ${MANAVA_NAV_SOURCES}
  PUBLIC_DEPS manava::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

file(GLOB MANAVA_NAV_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
list(FILTER MANAVA_NAV_UNIT_TESTS EXCLUDE REGEX "scenario_test|replay_test")
manava_test(navigation_test SOURCES ${MANAVA_NAV_UNIT_TESTS} DEPS manava::navigation)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/scenario_test.cpp)
  manava_test(navigation_scenario_test SOURCES test/scenario_test.cpp DEPS manava::navigation LABELS scenario)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/replay_test.cpp)
  manava_test(navigation_replay_test SOURCES test/replay_test.cpp DEPS manava::navigation LABELS slow)
endif()
