file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pregrasp-bench ${_src})
target_link_libraries(pregrasp-bench PRIVATE pregrasp CLI11::CLI11)
set_target_properties(pregrasp-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
