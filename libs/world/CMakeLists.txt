file(GLOB WORLD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
manava_library(world
  SOURCES ${WORLD_SOURCES}
  PUBLIC_DEPS manava::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt ${urdfdom_TARGETS} tinyxml orocos-kdl fcl Qhull::qhull_r assimp::assimp embree nlohmann_json::nlohmann_json)
target_include_directories(manava_world PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})

file(GLOB WORLD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
if(WORLD_TESTS)
manava_test(world_test SOURCES ${WORLD_TESTS} DEPS manava::world orocos-kdl ${urdfdom_LIBRARIES} nlohmann_json::nlohmann_json)
endif()
if(TARGET world_test)
  target_include_directories(world_test PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
endif()

# The Scene copy test once more under AddressSanitizer: a copy whose bodies point into a freed
# source is a heap-use-after-free report there, not a silently passing read.
manava_test(scene_copy_asan_test SOURCES test/scene_copy_test.cpp DEPS manava::world)
if(TARGET scene_copy_asan_test)
  target_compile_options(scene_copy_asan_test PRIVATE -fsanitize=address -fno-omit-frame-pointer)
  # Eigen switches to its own aligned malloc under ASan; the libraries (built without) use plain
  # malloc, so both sides must agree for vectors allocated in one and freed in the other.
  target_compile_definitions(scene_copy_asan_test PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  target_link_options(scene_copy_asan_test PRIVATE -fsanitize=address)
endif()
