# Situation assessment (thesis §5.4, §3.3): facts about agents and objects over time, attention,
# and each agent's own beliefs.
file(GLOB SITUATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/detectors/*.cpp)
manava_library(situation
  SOURCES ${SITUATION_SOURCES}
  PUBLIC_DEPS manava::perspective manava::world manava::core nlohmann_json::nlohmann_json)

manava_test(situation_test
  SOURCES test/fact_store_test.cpp test/object_states_test.cpp test/agent_states_test.cpp test/beliefs_test.cpp
          test/stream_test.cpp test/data_files_test.cpp test/attention_behaviour_test.cpp
  DEPS manava::situation)

# End-to-end tests of `manava facts` (the binary is built by apps/manava).
manava_test(situation_cli_test SOURCES test/facts_cli_test.cpp DEPS nlohmann_json::nlohmann_json)
if(TARGET situation_cli_test)
  add_dependencies(situation_cli_test manava)
endif()
