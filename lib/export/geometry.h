// `pregrasp-bench geometry`: what a picture of a scene or a run needs from the C++ side, as JSON
// (geometry_json.h). Several scenes share one process, so the arms' reach map is built once;
// the output is then {"scenes": [...]}. The scenes' lattices, surfaces and pushes are those of
// the runs (experiment/scene_setup.h), with the master seed and lattice of the runs of a given
// run directory.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pgb::bench {

struct GeometryRequest {
  std::vector<std::string> scenes;  ///< scene files; more than one: {"scenes": [...]}
  std::string run;                  ///< a run directory holding runs.jsonl, with `keys`
  std::vector<std::string> keys;    ///< records of `run`, at most one per scene
  std::string trajectory;           ///< a trajectory file (one scene; not with `run`)
  std::vector<double> to;           ///< push target x, y, theta (one scene; not with `run`)
  bool push = false;                ///< the push path (to the record's grasp, `to`, or o*)
  bool map = false;                 ///< the start-cost map
  bool plain_lattice = false;       ///< the paper's lattice, not restricted to the arms' reach
  int snapshots = 5;                ///< waypoints at which the links' primitives are written
  int threads = 1;                  ///< threads building the reach map (results do not change)
};

struct GeometryResult {
  nlohmann::json json;
  /// Some push target is not reached (or, with no target, no graspable pose is); the JSON
  /// says which.
  bool unreachable = false;
};

/// Checks the request before anything is computed; a bad request is an InputError naming the
/// flag, a missing or bad file an InputError naming the file (and the key or field).
GeometryResult sceneGeometry(const GeometryRequest& request);

}  // namespace pgb::bench
