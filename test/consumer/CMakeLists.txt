# A tiny program that embeds manava the two ways an integrator would (docs/embedding.md):
#   MANAVA_CONSUMER_MODE=package      find_package(manava) from an installed tree (CMAKE_PREFIX_PATH)
#   MANAVA_CONSUMER_MODE=subdirectory add_subdirectory(MANAVA_SOURCE_DIR)
# Run by CTest from manava's own build (cmake/consumer_tests.cmake).
cmake_minimum_required(VERSION 3.25)
project(manava_consumer LANGUAGES CXX)

set(MANAVA_CONSUMER_MODE package CACHE STRING "package or subdirectory")
if(MANAVA_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${MANAVA_SOURCE_DIR} manava EXCLUDE_FROM_ALL)
  foreach(option MANAVA_BUILD_TESTS MANAVA_BUILD_BENCH MANAVA_BUILD_APPS MANAVA_BUILD_PYTHON)
    if(${option})
      message(FATAL_ERROR "${option} is on although manava is not the top-level project")
    endif()
  endforeach()
else()
  find_package(manava 0.1 REQUIRED COMPONENTS core world perspective)
  message(STATUS "manava ${manava_VERSION}: data in ${manava_DATA_DIR}")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE manava::perspective)
