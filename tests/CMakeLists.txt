# Each folder tests/<name>/ with *_test.cpp files becomes one GoogleTest
# executable test_<name>, registered with CTest.
include(GoogleTest)
file(GLOB _dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_dirs})
  get_filename_component(name ${dir} NAME)
  file(GLOB _src CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(IS_DIRECTORY ${dir} AND _src)
    add_executable(test_${name} ${_src})
    target_link_libraries(test_${name} PRIVATE pregrasp GTest::gtest_main)
    target_compile_definitions(test_${name} PRIVATE PGB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                    PGB_BINARY_DIR="${CMAKE_BINARY_DIR}")
    if(TARGET ompl::ompl OR ompl_FOUND)
    endif()
    gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endif()
endforeach()
