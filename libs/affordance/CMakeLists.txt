# Affordance analysis (thesis ch. 5.2–5.3, 7.4): the object property database (grasps, compatible
# grasps, stable placements), agent–agent task candidates on Mightability Maps, agent–object,
# object–agent and agent–location affordances.
file(GLOB AFFORDANCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
manava_library(affordance
  SOURCES ${AFFORDANCE_SOURCES}
  PUBLIC_DEPS manava::situation manava::perspective manava::world manava::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt fcl embree)

manava_test(affordance_test
  SOURCES test/object_database_test.cpp test/params_test.cpp
  DEPS manava::affordance)
manava_test(affordance_tasks_test
  SOURCES test/tasks_test.cpp test/agent_affordances_test.cpp test/facts_test.cpp
  DEPS manava::affordance
  LABELS scenario)
manava_test(affordance_cli_test
  SOURCES test/cli_test.cpp
  DEPS manava::core nlohmann_json::nlohmann_json)
if(TARGET affordance_cli_test)
  add_dependencies(affordance_cli_test manava)
endif()
