cmake_minimum_required(VERSION 3.25)
project(manava VERSION 0.1.0 LANGUAGES CXX)

# manava builds as the top-level project (its CLI, tests, benchmarks, Python module) or as a
# library inside another project (add_subdirectory / FetchContent): then only the libraries are
# built and nothing global (build type, output directories, compiler launcher) is imposed.
# Installed, it is found with find_package(manava) (docs/embedding.md).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(MANAVA_BUILD_TESTS "Build the GoogleTest suites and the consumer/Python tests" ${PROJECT_IS_TOP_LEVEL})
option(MANAVA_BUILD_BENCH "Build the Google Benchmark binaries" ${PROJECT_IS_TOP_LEVEL})
option(MANAVA_BUILD_APPS "Build the manava command line" ${PROJECT_IS_TOP_LEVEL})
option(MANAVA_BUILD_PYTHON "Build the Python module (pybind11, Debian's python3)" ${PROJECT_IS_TOP_LEVEL})
option(MANAVA_INSTALL "Generate install rules (libraries, headers, data, CMake package)" ON)
option(BUILD_SHARED_LIBS "Build the manava libraries as shared libraries" OFF)

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  endif()
endif()

include(GNUInstallDirs)
include(${PROJECT_SOURCE_DIR}/cmake/manava.cmake)
manava_find_dependencies()
# Robustness builds (scripts/fuzz.sh, scripts/test-asan.sh): sanitizers on every target, and the
# libFuzzer targets of fuzz/ (clang).
set(MANAVA_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(MANAVA_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(MANAVA_SANITIZE)
  add_compile_options(-fsanitize=${MANAVA_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${MANAVA_SANITIZE})
endif()
if(MANAVA_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(MANAVA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()
if(MANAVA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# The bundled data (scenes, robots, parameters): in a build tree the source tree's data/, once
# installed <prefix>/${MANAVA_INSTALL_DATADIR}; at run time $MANAVA_DATA overrides both
# (manava::dataDir(), docs/embedding.md).
set(MANAVA_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
set(MANAVA_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)
set(MANAVA_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/manava/data CACHE STRING
    "Where the bundled data is installed, relative to the prefix")
set(MANAVA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/manava CACHE STRING
    "Where manavaConfig.cmake is installed, relative to the prefix")

# Layers, lowest first: each may only depend on those listed before it (see docs/ARCHITECTURE.md).
# MANAVA_SKIP_LAYERS: layers to leave out (e.g. "navigation;guide" to embed only the 3D engine).
set(MANAVA_SKIP_LAYERS "" CACHE STRING "Layers not to build")
manava_data_location()
foreach(layer ${MANAVA_ALL_LAYERS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/libs/${layer}/CMakeLists.txt AND NOT layer IN_LIST MANAVA_SKIP_LAYERS)
    add_subdirectory(libs/${layer})
  endif()
endforeach()
if(MANAVA_BUILD_APPS)
  # The browser viewer needs the 3D and navigation layers; left out with them.
  if(TARGET manava_perspective AND TARGET manava_navigation)
    add_subdirectory(apps/viewer)
  endif()
  add_subdirectory(apps/manava)
endif()
if(MANAVA_FUZZ)
  add_subdirectory(fuzz)
endif()
manava_write_build_paths()
if(MANAVA_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(MANAVA_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
if(MANAVA_INSTALL)
  manava_install_package()
endif()
if(MANAVA_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/test/consumer/CMakeLists.txt)
  include(${PROJECT_SOURCE_DIR}/cmake/consumer_tests.cmake)
endif()
