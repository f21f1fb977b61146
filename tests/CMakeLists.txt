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
    if(name STREQUAL "push")
      # Independent references for the lattice: OMPL's Dubins / Reeds-Shepp lengths and
      # FCL's exact collision test.
      find_package(ompl REQUIRED PATHS /usr/share/ompl/cmake)
      target_include_directories(test_${name} SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
      # Debian's config also lists Boost development libraries that need not be installed;
      # libompl.so records its own runtime dependencies, so link what exists.
      set(_ompl_libs "")
      foreach(_lib ${OMPL_LIBRARIES})
        if(NOT IS_ABSOLUTE "${_lib}" OR EXISTS "${_lib}")
          list(APPEND _ompl_libs "${_lib}")
        endif()
      endforeach()
      target_link_libraries(test_${name} PRIVATE ${_ompl_libs} fcl)
    endif()
    if(name STREQUAL "cli")
      # Runs the real binary.
      add_dependencies(test_${name} pregrasp-bench)
      target_compile_definitions(test_${name} PRIVATE PGB_CLI="$<TARGET_FILE:pregrasp-bench>")
    endif()
    gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  endif()
endforeach()
