# Human-aware manipulation planner (thesis ch. 7): staged search over grasps x places x
# orientations with the human's effort, KDL IK, FCL collision, Embree visibility, OMPL motion.
# OMPL's exported link list names the boost development libraries (absent when only the runtime
# is installed); the planner needs libompl itself only, which carries its boost dependencies.
find_package(ompl REQUIRED)
find_library(MANAVA_OMPL_LIBRARY NAMES ompl REQUIRED)
file(GLOB MANIPULATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
manava_library(manipulation
  SOURCES ${MANIPULATION_SOURCES}
  PUBLIC_DEPS manava::affordance manava::perspective manava::world manava::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt orocos-kdl ${MANAVA_OMPL_LIBRARY} yaml-cpp ${CMAKE_DL_LIBS})
# liborocos-kdl first in the load order of every binary that links the planner: libompl exports
# its own (older-Eigen) Eigen::JacobiSVD<MatrixXd>::allocate, and the first library in the order
# serves KDL's calls too; KDL's LMA IK then aborts (arm_kinematics.cpp, docs/manipulation.md "IK").
# Link options precede the objects and libraries on the link line, hence --no-as-needed.
target_link_options(manava_manipulation INTERFACE "LINKER:--push-state,--no-as-needed" "-lorocos-kdl" "LINKER:--pop-state")
target_include_directories(manava_manipulation SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})

manava_test(manipulation_test
  SOURCES test/pipeline_test.cpp test/arm_kinematics_test.cpp test/params_test.cpp test/planner_test.cpp test/checkers.cpp test/jido_reach_test.cpp
  DEPS manava::manipulation fmt::fmt nlohmann_json::nlohmann_json LABELS scenario)
manava_test(manipulation_cli_test SOURCES test/plan_cli_test.cpp DEPS manava::core nlohmann_json::nlohmann_json LABELS unit)
if(TARGET manipulation_cli_test)
  add_dependencies(manipulation_cli_test manava)
endif()
manava_test(manipulation_slow_test
  SOURCES test/agreement_slow_test.cpp test/brute_force_test.cpp
  DEPS manava::manipulation manava::affordance LABELS slow)
