# Socially-aware navigation (thesis ch. 6.1–6.3): structure, rules, planner, simulator, metrics.
file(GLOB MANAVA_NAV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
manava_library(navigation
  SOURCES ${MANAVA_NAV_SOURCES}
  PUBLIC_DEPS manava::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

file(GLOB MANAVA_NAV_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
list(FILTER MANAVA_NAV_UNIT_TESTS EXCLUDE REGEX "scenario_test|replay_test|navigate_cli_test")
manava_test(navigation_test SOURCES ${MANAVA_NAV_UNIT_TESTS} DEPS manava::navigation)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/scenario_test.cpp)
  manava_test(navigation_scenario_test SOURCES test/scenario_test.cpp DEPS manava::navigation LABELS scenario)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/replay_test.cpp)
  manava_test(navigation_replay_test SOURCES test/replay_test.cpp DEPS manava::navigation LABELS slow)
endif()
# The `manava navigate` command end to end (needs the binary; skips when it is not built).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/navigate_cli_test.cpp)
  manava_test(navigation_cli_test SOURCES test/navigate_cli_test.cpp
    DEPS manava::navigation nlohmann_json::nlohmann_json LABELS unit)
  if(TARGET navigation_cli_test)
    add_dependencies(navigation_cli_test manava)
  endif()
endif()
