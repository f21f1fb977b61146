# One static library per concern (see README "Layout"). A folder depends only on
# folders listed before it. A folder with no sources yet is skipped.
function(pgb_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_library(pgb_${name} STATIC ${_src})
  target_include_directories(pgb_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(dep ${ARG_DEPS})
    if(TARGET ${dep} OR NOT dep MATCHES "^pgb_")
      target_link_libraries(pgb_${name} PUBLIC ${dep})
    endif()
  endforeach()
endfunction()

pgb_library(core DEPS Eigen3::Eigen)
# Only this generated file changes with the git revision.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/core/version.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
target_sources(pgb_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
pgb_library(robot DEPS pgb_core urdfdom::urdfdom_model)
pgb_library(world DEPS pgb_robot pgb_core fcl)
pgb_library(scene DEPS pgb_world pgb_robot pgb_core yaml-cpp urdfdom::urdfdom_model assimp::assimp
            ${OCTOMAP_LIBRARIES})
pgb_library(push DEPS pgb_scene pgb_robot pgb_core)
pgb_library(chomp DEPS pgb_world pgb_robot pgb_core)
pgb_library(tasks DEPS pgb_scene pgb_push pgb_chomp Threads::Threads)
pgb_library(drill DEPS pgb_tasks pgb_chomp pgb_robot)
# The experiment tool (lib/README.md): the record schema, its analysis, the OMPL baselines,
# the runs themselves and the batches of them.
pgb_library(records DEPS pgb_tasks nlohmann_json::nlohmann_json)
pgb_library(analysis DEPS pgb_records)
pgb_library(baselines DEPS pgb_records pgb_tasks pgb_ompl)
pgb_library(experiment DEPS pgb_baselines pgb_analysis pgb_records pgb_drill Threads::Threads)
pgb_library(batch DEPS pgb_experiment pgb_analysis pgb_records Threads::Threads)
pgb_library(export DEPS pgb_experiment pgb_records)

# Everything, for the app and the tests.
add_library(pregrasp INTERFACE)
foreach(l core robot world scene push chomp tasks drill records analysis baselines experiment batch
          export)
  if(TARGET pgb_${l})
    target_link_libraries(pregrasp INTERFACE pgb_${l})
  endif()
endforeach()
target_link_libraries(pregrasp INTERFACE nlohmann_json::nlohmann_json Threads::Threads)

# The fuzz targets (tests/fuzz/) read scenes (core, scene) and JSON records and summaries
# (records, analysis): coverage hooks there only.
if(PGB_FUZZ)
  foreach(l core scene records analysis)
    target_compile_options(pgb_${l} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()
