# cmake -DMODE=package|subdirectory -DWORK=dir -DMANAVA_SOURCE_DIR=... -DMANAVA_BUILD_DIR=...
#       [-DGENERATOR=] [-DBUILD_TYPE=] [-DLAUNCHER=] [-DPYTHON=] [-DPYTHON_DIR=] -P run_consumer.cmake
# Builds and runs test/consumer against manava; fails with the step's output on any error.
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer (${MODE}): ${what} failed (${rc}):\n${out}")
  endif()
  message(STATUS "consumer (${MODE}): ${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# WORK is the consumer's build folder; the package mode installs into WORK-prefix.
file(REMOVE_RECURSE ${WORK} ${WORK}-prefix ${WORK}-moved)
set(cfg -S ${MANAVA_SOURCE_DIR}/test/consumer -B ${WORK} -DMANAVA_CONSUMER_MODE=${MODE})
if(GENERATOR)
  list(APPEND cfg -G ${GENERATOR})
endif()
if(BUILD_TYPE)
  list(APPEND cfg -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
endif()
if(LAUNCHER)
  list(APPEND cfg -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()

if(MODE STREQUAL "package")
  set(prefix ${WORK}-prefix)
  step("cmake --install" ${CMAKE_COMMAND} --install ${MANAVA_BUILD_DIR} --prefix ${prefix})
  step("configure against the install" ${CMAKE_COMMAND} ${cfg} -DCMAKE_PREFIX_PATH=${prefix})
  step("build" ${CMAKE_COMMAND} --build ${WORK} --target consumer)
  step("run" ${WORK}/consumer ${prefix}/${DATA_SUBDIR})
  message(STATUS "${step_output}")
  if(PYTHON AND PYTHON_DIR AND EXISTS ${prefix}/${PYTHON_DIR}/manava)
    # The installed module finds the installed data beside it, also once the tree is moved.
    file(RENAME ${prefix} ${WORK}-moved)
    step("import the installed, moved module" ${CMAKE_COMMAND} -E env --unset=MANAVA_DATA
         PYTHONPATH=${WORK}-moved/${PYTHON_DIR} ${PYTHON} -c
         "import manava, sys; d = manava.data_dir(); print(manava.__file__, d); sys.exit(0 if d.startswith('${WORK}-moved/') else 1)")
    message(STATUS "${step_output}")
  endif()
else()
  step("configure with add_subdirectory" ${CMAKE_COMMAND} ${cfg} -DMANAVA_SOURCE_DIR=${MANAVA_SOURCE_DIR})
  step("build" ${CMAKE_COMMAND} --build ${WORK} --target consumer)
  step("run" ${WORK}/consumer ${MANAVA_SOURCE_DIR}/data)
  message(STATUS "${step_output}")
endif()
file(REMOVE_RECURSE ${WORK} ${WORK}-prefix ${WORK}-moved)
