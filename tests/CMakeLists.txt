# Each folder tests/<name>/ with *_test.cpp files becomes one GoogleTest
# executable test_<name>, registered with CTest.
file(GLOB _dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_dirs})
  get_filename_component(name ${dir} NAME)
  file(GLOB _src CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(IS_DIRECTORY ${dir} AND _src)
    add_executable(test_${name} ${_src})
    if(name MATCHES "^(runner|scene)$")
      # Their files share the names of their helpers.
      set_target_properties(test_${name} PROPERTIES UNITY_BUILD OFF)
    endif()
    target_link_libraries(test_${name} PRIVATE pregrasp GTest::gtest_main)
    # Shared test helpers: #include "common/..." (tests/common/ holds headers only).
    target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${name} PRIVATE PGB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                    PGB_BINARY_DIR="${CMAKE_BINARY_DIR}")
    if(name STREQUAL "push")
      # Independent references for the lattice: OMPL's Dubins / Reeds-Shepp lengths and
      # FCL's exact collision test.
      target_link_libraries(test_${name} PRIVATE pgb_ompl fcl)
    endif()
    if(name STREQUAL "cli")
      # Runs the real binary.
      add_dependencies(test_${name} pregrasp-bench)
      target_compile_definitions(test_${name} PRIVATE PGB_CLI="$<TARGET_FILE:pregrasp-bench>")
    endif()
    # One CTest test per executable (or per GoogleTest shard of it), not per test: the tests
    # of one process share the scene contexts, distance fields and reach maps they build,
    # which are most of their time. One test: build/tests/test_<name> --gtest_filter=...
    set(_shards 1)
    set(_cost 1)
    if(name STREQUAL "descent")
      set(_shards 3)  # three tests, each over every bundled book case
      set(_cost 60)
    elseif(name MATCHES "^(tasks|runner)$")
      set(_shards 2)
      set(_cost 50)  # started first by ctest -j on a machine with no earlier timings
    endif()
    math(EXPR _last "${_shards} - 1")
    foreach(i RANGE ${_last})
      set(_test test_${name})
      if(_shards GREATER 1)
        set(_test test_${name}_shard${i})
      endif()
      add_test(NAME ${_test} COMMAND test_${name} --gtest_brief=1
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      set_tests_properties(${_test} PROPERTIES TIMEOUT 1200 COST ${_cost} ENVIRONMENT
                           "GTEST_TOTAL_SHARDS=${_shards};GTEST_SHARD_INDEX=${i}")
    endforeach()
  endif()
endforeach()

# Command-line tests of batch runs (tests/cli/batch_cli.py): kill -9 and resume, SIGINT and
# SIGTERM, shards and merge, jobs, the run time limit, usage errors, sweeps, time matching,
# book and drill scenes in one batch, resume against other inputs, the directory lock, the
# memory of validate on a large scene, optimize and push reproducing run's records.
# The uninterrupted run they compare with is made once, by cli_reference (a CTest fixture).
set(PGB_PYTHON3 /usr/bin/python3 CACHE FILEPATH "Python 3 of the script tests")
set(PGB_CLI_REF ${CMAKE_CURRENT_BINARY_DIR}/cli_reference)
foreach(t reference kill_resume interrupt_int interrupt_term shards_merge jobs time_limit usage
          sweep time_matched drill resume_guard lock input_memory single_runs)
  add_test(NAME cli_${t}
           COMMAND ${PGB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/batch_cli.py
                   --bin $<TARGET_FILE:pregrasp-bench> --ref ${PGB_CLI_REF} ${t}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli_${t} PROPERTIES TIMEOUT 600)
  if(t STREQUAL "reference")
    set_tests_properties(cli_${t} PROPERTIES FIXTURES_SETUP pgb_cli_reference)
  else()
    set_tests_properties(cli_${t} PROPERTIES FIXTURES_REQUIRED pgb_cli_reference)
  endif()
endforeach()

# The script tests (tests/scripts/, scripts/*.py), one CTest test per module, so that ctest -j
# runs them beside the C++ tests. They run the binary built here (PGB_BIN) with Debian's
# Python, which sees the python3-* packages scripts/setup.sh installs.
file(GLOB PGB_SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_*.py)
foreach(path ${PGB_SCRIPT_TESTS})
  get_filename_component(module ${path} NAME_WE)
  add_test(NAME script_${module}
           COMMAND ${PGB_PYTHON3} -m unittest ${module}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
  set_tests_properties(script_${module} PROPERTIES TIMEOUT 600 ENVIRONMENT
                       "PGB_BIN=$<TARGET_FILE:pregrasp-bench>;MPLBACKEND=Agg")
  # The two that run the binary on scenes (50 s and 25 s in Release) start early.
  if(module MATCHES "^test_(render|generated_set)$")
    set_tests_properties(script_${module} PROPERTIES COST 40)
  endif()
endforeach()
