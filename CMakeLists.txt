cmake_minimum_required(VERSION 3.16)
project(pregrasp_bench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PGB_WERROR "Treat warnings as errors" OFF)
option(PGB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PGB_BUILD_TESTS "Build the test suite" ON)
option(PGB_BUILD_BENCHMARKS "Build pregrasp-microbench" ON)
# libFuzzer targets (tests/fuzz/, clang only): everything is compiled with ASan + UBSan, the
# input readers with coverage instrumentation too; scripts/fuzz.sh builds and runs them, and
# scripts/sanitize.sh runs the test suite in the same build.
option(PGB_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
# Unity builds: each target's sources compiled in batches of 8 as one file, which parses the
# Eigen, FCL and JSON headers and instantiates their templates once per batch (about half
# the build time). Names at file scope (anonymous namespaces included) must therefore be
# unique within a folder; PGB_UNITY=OFF compiles file by file (faster rebuilds of one file).
option(PGB_UNITY "Compile each target's sources in batches (unity build)" ON)
if(PGB_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(PGB_WERROR)
  add_compile_options(-Werror)
endif()
if(PGB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PGB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PGB_FUZZ needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # ASan + UBSan everywhere; libFuzzer's coverage hooks only on the libraries whose input
  # readers the fuzz targets drive (lib/CMakeLists.txt), so that the numerical code the
  # sanitized test suite runs in the same build is not slowed by them.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
# assimp (Debian's libassimp-dev): the mesh files world files name (STL, OBJ, COLLADA, ...).
find_package(assimp REQUIRED)
# octomap (Debian's liboctomap-dev, which FCL is built with): the octomaps of planning scenes.
find_package(octomap REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# OMPL (Debian's libompl-dev): the baselines and the lattice's reference lengths.
find_package(ompl REQUIRED PATHS /usr/share/ompl/cmake)
# Debian's config also lists Boost development libraries that need not be installed;
# libompl.so records its own runtime dependencies, so link what exists.
add_library(pgb_ompl INTERFACE)
target_include_directories(pgb_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
foreach(_lib ${OMPL_LIBRARIES})
  if(NOT IS_ABSOLUTE "${_lib}" OR EXISTS "${_lib}")
    target_link_libraries(pgb_ompl INTERFACE "${_lib}")
  endif()
endforeach()

# The git revision is recorded in every run manifest.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE PGB_GIT_SHA OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT PGB_GIT_SHA)
  set(PGB_GIT_SHA "unknown")
endif()
# Re-configure (and so re-read the revision) whenever HEAD moves: a commit, checkout or merge
# appends to the HEAD log (.git/logs/HEAD; in a linked worktree, that worktree's own).
execute_process(COMMAND git rev-parse --path-format=absolute --git-path logs/HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE PGB_HEAD_LOG OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(PGB_HEAD_LOG AND EXISTS ${PGB_HEAD_LOG})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PGB_HEAD_LOG})
endif()

add_subdirectory(lib)
add_subdirectory(app)

if(PGB_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PGB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()
if(PGB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
