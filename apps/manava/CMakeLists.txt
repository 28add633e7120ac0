# The `manava` command line: git-style subcommands, no reasoning of its own.
file(GLOB MANAVA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(manava ${MANAVA_CLI_SOURCES})
target_compile_options(manava PRIVATE ${MANAVA_WARNINGS})
target_link_libraries(manava PRIVATE manava::core CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
foreach(layer world perspective situation affordance navigation guide)
  if(TARGET manava_${layer})
    target_link_libraries(manava PRIVATE manava::${layer})
    string(TOUPPER ${layer} LAYER_UP)
    target_compile_definitions(manava PRIVATE MANAVA_HAS_${LAYER_UP}=1)
  endif()
endforeach()

# End-to-end tests of the binary: exit codes, outputs, no partial files.
manava_test(cli_test SOURCES test/cli_test.cpp DEPS manava::core nlohmann_json::nlohmann_json LABELS unit)
if(TARGET cli_test)
  add_dependencies(cli_test manava)
  target_compile_definitions(cli_test PRIVATE MANAVA_EXE="$<TARGET_FILE:manava>")
endif()
