file(GLOB WORLD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
manava_library(world
  SOURCES ${WORLD_SOURCES}
  PUBLIC_DEPS manava::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt ${urdfdom_LIBRARIES} orocos-kdl fcl Qhull::qhull_r assimp::assimp embree nlohmann_json::nlohmann_json)
target_include_directories(manava_world PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})

file(GLOB WORLD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
if(WORLD_TESTS)
manava_test(world_test SOURCES ${WORLD_TESTS} DEPS manava::world orocos-kdl ${urdfdom_LIBRARIES} nlohmann_json::nlohmann_json)
endif()
if(TARGET world_test)
  target_include_directories(world_test PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
endif()
