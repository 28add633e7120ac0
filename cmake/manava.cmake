# Helpers shared by every layer's CMakeLists.

set(MANAVA_WARNINGS -Wall -Wextra -Wpedantic -Wno-deprecated-copy -Wno-class-memaccess -Wno-restrict -Wno-maybe-uninitialized -Wno-array-bounds -Wno-stringop-overflow)

# manava_library(<layer> SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Defines target manava_<layer> (alias manava::<layer>) from libs/<layer>/{include,src}.
function(manava_library layer)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(manava_${layer} STATIC ${ARG_SOURCES})
  add_library(manava::${layer} ALIAS manava_${layer})
  target_include_directories(manava_${layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(manava_${layer} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(manava_${layer} PRIVATE ${MANAVA_WARNINGS})
  target_compile_definitions(manava_${layer} PRIVATE
    MANAVA_DATA_DIR="${MANAVA_DATA_DIR}" MANAVA_SHARED_DIR="${MANAVA_SHARED_DIR}")
endfunction()

# manava_test(<name> SOURCES ... DEPS ... [LABELS ...])
# One GoogleTest binary; each TEST becomes a CTest case with the given labels (default: unit).
function(manava_test name)
  if(NOT MANAVA_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_options(${name} PRIVATE ${MANAVA_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    MANAVA_DATA_DIR="${MANAVA_DATA_DIR}" MANAVA_SHARED_DIR="${MANAVA_SHARED_DIR}"
    MANAVA_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}" MANAVA_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()
