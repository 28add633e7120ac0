# The social robot guide (thesis ch. 6.4–6.5): belief about joint commitment, the data-driven
# guide state machine, goal-oriented re-engagement, the simulated guided person and baselines.
file(GLOB MANAVA_GUIDE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
manava_library(guide
  SOURCES ${MANAVA_GUIDE_SOURCES}
  PUBLIC_DEPS manava::navigation
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

manava_test(guide_test SOURCES test/belief_test.cpp test/config_test.cpp test/reengage_test.cpp
  DEPS manava::guide LABELS unit)
manava_test(guide_scenario_test SOURCES test/scenario_test.cpp DEPS manava::guide LABELS scenario)
