# libFuzzer targets (clang only): configure with -DMANAVA_FUZZ=ON, see scripts/fuzz.sh.
# Every library is then compiled with -fsanitize=fuzzer-no-link plus the sanitizers of
# MANAVA_SANITIZE; each target links libFuzzer's main.
set(MANAVA_FUZZ_TARGETS
  fuzz_scene_yaml:world fuzz_urdf:world fuzz_mesh:world fuzz_world_stream:world
  fuzz_map:navigation fuzz_tracks_csv:navigation fuzz_params:guide)
foreach(entry ${MANAVA_FUZZ_TARGETS})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 target)
  list(GET parts 1 layer)
  if(NOT TARGET manava_${layer})
    continue()
  endif()
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE manava::${layer})
  if(layer STREQUAL "guide")
    target_link_libraries(${target} PRIVATE manava::navigation)
  endif()
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${target} PRIVATE ${MANAVA_GENERATED_DIR})
endforeach()
