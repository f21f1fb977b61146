# libFuzzer targets (PGB_FUZZ=ON, clang): scripts/fuzz.sh configures build-fuzz/ and
# runs them with a seed corpus and a time limit.
add_executable(scene_loader_fuzz scene_loader_fuzz.cpp)
target_link_libraries(scene_loader_fuzz PRIVATE pgb_scene)
target_compile_definitions(scene_loader_fuzz PRIVATE PGB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_options(scene_loader_fuzz PRIVATE -fsanitize=fuzzer)
set_target_properties(scene_loader_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
