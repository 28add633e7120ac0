# The Python module `manava` (pybind11 from Debian, for Debian's python3): a package folder
# manava/ holding the compiled _manava extension, __init__.py, typed stubs (_manava.pyi) and
# py.typed. In the build tree it is assembled in build/python/manava (PYTHONPATH=build/python);
# installed into <prefix>/${MANAVA_INSTALL_PYTHONDIR}. docs/python.md.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's python3, not a python found first on PATH
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
set(Python3_EXECUTABLE ${Python3_EXECUTABLE} CACHE FILEPATH "The python3 the module is built for" FORCE)
set(MANAVA_INSTALL_PYTHONDIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE STRING
    "Where the manava Python package is installed, relative to the prefix (Debian's site layout)")

file(GLOB MANAVA_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Bindings of a layer that is not built (MANAVA_SKIP_LAYERS) are left out with it.
foreach(layer perspective situation affordance manipulation navigation guide)
  if(NOT TARGET manava_${layer})
    list(REMOVE_ITEM MANAVA_PY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/bind_${layer}.cpp)
  endif()
endforeach()
pybind11_add_module(_manava MODULE NO_EXTRAS ${MANAVA_PY_SOURCES})
target_compile_options(_manava PRIVATE ${MANAVA_WARNINGS})
target_link_libraries(_manava PRIVATE manava::core nlohmann_json::nlohmann_json)
foreach(layer world perspective situation affordance manipulation navigation guide)
  if(TARGET manava_${layer})
    target_link_libraries(_manava PRIVATE manava::${layer})
    string(TOUPPER ${layer} LAYER_UP)
    target_compile_definitions(_manava PRIVATE MANAVA_HAS_${LAYER_UP}=1)
  endif()
endforeach()
set(pkg ${PROJECT_BINARY_DIR}/python/manava)
set_target_properties(_manava PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${pkg})
# Shared manava libraries: the installed module finds them in <prefix>/lib.
file(RELATIVE_PATH _manava_py_to_lib ${CMAKE_INSTALL_PREFIX}/${MANAVA_INSTALL_PYTHONDIR}/manava
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(_manava PROPERTIES INSTALL_RPATH "$ORIGIN/${_manava_py_to_lib}")

set(MANAVA_PY_FILES __init__.py _manava.pyi py.typed)
foreach(f ${MANAVA_PY_FILES})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/manava/${f} ${pkg}/${f} COPYONLY)
endforeach()

if(MANAVA_INSTALL)
  install(TARGETS _manava LIBRARY DESTINATION ${MANAVA_INSTALL_PYTHONDIR}/manava)
  list(TRANSFORM MANAVA_PY_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/manava/)
  install(FILES ${MANAVA_PY_FILES} DESTINATION ${MANAVA_INSTALL_PYTHONDIR}/manava)
endif()

if(MANAVA_BUILD_TESTS)
  # pytest over python/tests, and every example under examples/python run as a user would.
  set(env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1)
  add_test(NAME python_tests COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES LABELS unit ENVIRONMENT "${env}" TIMEOUT 300)
  file(GLOB MANAVA_PY_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
  foreach(ex ${MANAVA_PY_EXAMPLES})
    get_filename_component(name ${ex} NAME_WE)
    add_test(NAME python_example_${name} COMMAND ${Python3_EXECUTABLE} ${ex} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python_example_${name} PROPERTIES LABELS unit ENVIRONMENT "${env}" TIMEOUT 300)
  endforeach()
endif()
