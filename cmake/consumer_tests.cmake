# CTest cases that build test/consumer against this manava the two ways an integrator would:
# from an installed tree (`cmake --install` into a scratch prefix, then find_package) and by
# add_subdirectory of the source tree. Each configures, builds and runs the consumer
# (cmake/run_consumer.cmake); label `slow` (about a minute each on two cores).
set(_manava_consumer_common
    -DMANAVA_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DMANAVA_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DGENERATOR=${CMAKE_GENERATOR}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DPYTHON=${Python3_EXECUTABLE}
    -DPYTHON_DIR=${MANAVA_INSTALL_PYTHONDIR}
    -DDATA_SUBDIR=${MANAVA_INSTALL_DATADIR})
# Scratch build folders beside build/ (not inside it): at the same depth as build/, compile lines
# seen from there match the main build's, so ccache (base_dir) can serve the subdirectory build.
get_filename_component(_manava_scratch ${PROJECT_BINARY_DIR}/.. ABSOLUTE)
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND} -DMODE=package -DWORK=${_manava_scratch}/.consumer-package ${_manava_consumer_common}
                 -P ${PROJECT_SOURCE_DIR}/cmake/run_consumer.cmake)
add_test(NAME consumer_add_subdirectory
         COMMAND ${CMAKE_COMMAND} -DMODE=subdirectory -DWORK=${_manava_scratch}/.consumer-subdirectory
                 ${_manava_consumer_common} -P ${PROJECT_SOURCE_DIR}/cmake/run_consumer.cmake)
set_tests_properties(consumer_find_package consumer_add_subdirectory PROPERTIES LABELS slow TIMEOUT 900 RUN_SERIAL ON)
