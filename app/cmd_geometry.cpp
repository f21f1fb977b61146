// `pregrasp-bench geometry SCENE... [--run DIR --key KEY... | --trajectory FILE] [--push] [--map]
// [--to x,y,theta] [--snapshots N] [--plain-lattice] [--out FILE.json]`: what a picture of a scene
// or a run needs from the C++ side, as JSON in world coordinates (lib/export/geometry.h):
// the support, the obstacles' primitives, the robot's fixed links, the object's start, the goal,
// the constraint surface; with --push the push path (object poses, the pushed side and contact
// of every segment, the hand's box and the push arm's hand positions); with --map the start-cost
// map u_R* as a grid (least over headings, reachable cells only) with the obstacle cells and o*;
// with a trajectory (a record's, or a file's) the object's pose at every waypoint and the
// robot's link primitives at a few snapshots. Several scenes: {"scenes": [...]}.
// scripts/render.py draws it. Exit 0 on success, 1 when a push target is unreachable (the JSON
// is written), 2 on bad input (nothing written).
#include <algorithm>
#include <memory>
#include <thread>

#include "app/cli_checks.h"
#include "app/command.h"
#include "app/json_output.h"
#include "core/error.h"
#include "export/geometry.h"

namespace pgb::app {
namespace {

const CommandRegistrar kGeometryRegistrar(
    "geometry",
    "World geometry of scenes, push paths, start-cost maps and a run's arm motion (JSON, for "
    "scripts/render.py)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<bench::GeometryRequest>();
      auto out = std::make_shared<std::string>();
      sub.add_option("scenes", a->scenes,
                     "scene YAML files (more than one: {\"scenes\": [...]} in their order)")
          ->required();
      sub.add_option("--run", a->run, "run directory holding runs.jsonl");
      sub.add_option("--key", a->keys,
                     "key of a run record in --run (repeatable, at most one per scene): its "
                     "trajectory and grasp pose");
      sub.add_option("--trajectory", a->trajectory,
                     "JSON file with a trajectory (a list of joint vectors, or an object with "
                     "\"trajectory\", as optimize --out writes); one scene only");
      sub.add_flag("--push", a->push,
                   "the push path to the record's grasp pose (--key), to --to, or to the "
                   "least-cost graspable pose");
      sub.add_flag("--map", a->map, "the start-cost map u_R* as a grid");
      sub.add_option("--to", a->to, "push target x,y,theta (m, m, rad); one scene only")
          ->delimiter(',')
          ->check(finiteNumber());
      sub.add_option("--snapshots", a->snapshots,
                     "waypoints at which the robot's primitives are written (default 5)");
      sub.add_flag("--plain-lattice", a->plain_lattice,
                   "do not restrict the lattice to the sides an arm can push (default: as the "
                   "runs of --run were made, else restricted, as configs/book.yaml)");
      sub.add_option("--out", *out, "write the JSON here instead of stdout")->check(nonEmptyPath());
      return [a, out] {
        // The reach map is the same for any thread count: use every core.
        a->threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        const bench::GeometryResult r = bench::sceneGeometry(*a);
        writeJson(r.json, *out);
        return r.unreachable ? kExitCheckFailed : kExitOk;
      };
    });

}  // namespace
}  // namespace pgb::app
