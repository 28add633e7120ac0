# The browser viewer: view-document builders, the 127.0.0.1 HTTP server and the embedded front end
# (apps/viewer/web, bundled by esbuild). Linked into `manava` (`manava view`, demo's report.html).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(VIEWER_WEB ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(VIEWER_DIST ${CMAKE_BINARY_DIR}/viewer-web)
find_program(MANAVA_NODE node)
set(viewer_dist_files "")
if(MANAVA_NODE AND EXISTS ${VIEWER_WEB}/node_modules/esbuild/package.json
   AND EXISTS ${VIEWER_WEB}/node_modules/three/package.json)
  set(MANAVA_VIEWER_BUNDLED ON)
  file(GLOB_RECURSE viewer_web_sources CONFIGURE_DEPENDS ${VIEWER_WEB}/src/*)
  set(viewer_dist_files ${VIEWER_DIST}/index.html ${VIEWER_DIST}/viewer.js ${VIEWER_DIST}/viewer.css)
  add_custom_command(
    OUTPUT ${viewer_dist_files}
    COMMAND ${MANAVA_NODE} build.mjs --outdir ${VIEWER_DIST}
    WORKING_DIRECTORY ${VIEWER_WEB}
    DEPENDS ${viewer_web_sources} ${VIEWER_WEB}/build.mjs ${VIEWER_WEB}/index.html ${VIEWER_WEB}/package-lock.json
    COMMENT "Bundling the viewer's front end (esbuild)")
else()
  set(MANAVA_VIEWER_BUNDLED OFF)
  message(WARNING "manava viewer: Node.js or apps/viewer/web/node_modules is missing, so the page is only a "
                  "notice. scripts/build.sh installs nodejs/npm and runs `npm ci` in apps/viewer/web.")
endif()
set(MANAVA_VIEWER_BUNDLED ${MANAVA_VIEWER_BUNDLED} PARENT_SCOPE)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp -DDIST=${VIEWER_DIST}
          -DBUNDLED=${MANAVA_VIEWER_BUNDLED} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake ${viewer_dist_files}
  COMMENT "Embedding the viewer's front end")

add_library(manava_viewer STATIC src/view_data.cpp src/server.cpp src/page.cpp
                                 ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp)
add_library(manava::viewer ALIAS manava_viewer)
target_include_directories(manava_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(manava_viewer PUBLIC manava::world manava::perspective manava::navigation nlohmann_json::nlohmann_json
                                    PRIVATE PkgConfig::HTTPLIB Threads::Threads)
target_compile_options(manava_viewer PRIVATE ${MANAVA_WARNINGS})

manava_test(viewer_test SOURCES test/server_test.cpp test/view_data_test.cpp
            DEPS manava::viewer PkgConfig::HTTPLIB LABELS unit)
if(TARGET viewer_test)
  add_dependencies(viewer_test manava)
  # Headless Chromium through playwright-core (docs/viewer.md); exit 77 = skipped with a reason.
  if(MANAVA_NODE)
    add_test(NAME viewer_browser COMMAND ${CMAKE_COMMAND} -E env MANAVA_EXE=$<TARGET_FILE:manava>
                                         MANAVA_ARTEFACTS=${CMAKE_BINARY_DIR}/viewer-artefacts
                                         MANAVA_VIEWER_BUNDLED=${MANAVA_VIEWER_BUNDLED}
                                         ${MANAVA_NODE} ${VIEWER_WEB}/test/browser_test.mjs)
  else()
    add_test(NAME viewer_browser COMMAND sh -c "echo 'SKIPPED: Node.js (node) is not installed'; exit 77")
  endif()
  set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 LABELS "browser" TIMEOUT 120)
endif()
