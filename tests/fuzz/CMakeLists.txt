# libFuzzer targets (PGB_FUZZ=ON, clang): scripts/fuzz.sh configures build-san/ and
# runs them with a seed corpus and a time limit.
add_executable(scene_loader_fuzz scene_loader_fuzz.cpp)
target_link_libraries(scene_loader_fuzz PRIVATE pgb_scene)
target_compile_definitions(scene_loader_fuzz PRIVATE PGB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_options(scene_loader_fuzz PRIVATE -fsanitize=fuzzer)
set_target_properties(scene_loader_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The JSON readers: summary.json (check) and runs.jsonl records (merge, run --resume).
add_executable(json_readers_fuzz json_readers_fuzz.cpp)
target_link_libraries(json_readers_fuzz PRIVATE pgb_analysis pgb_records)
target_link_options(json_readers_fuzz PRIVATE -fsanitize=fuzzer)
set_target_properties(json_readers_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The included world files' own formats: MoveIt's .scene text and octomap data.
add_executable(world_readers_fuzz world_readers_fuzz.cpp)
target_link_libraries(world_readers_fuzz PRIVATE pgb_scene)
target_link_options(world_readers_fuzz PRIVATE -fsanitize=fuzzer)
set_target_properties(world_readers_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
