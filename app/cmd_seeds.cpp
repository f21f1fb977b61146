// `pregrasp-bench seeds SCENE --count 14 --rng-seed S [--out FILE]`: samples seed
// trajectories (starts uniform on the constraint surface, by IK, collision-free) and
// writes them as YAML (default scenes/seeds/<scene>.yaml beside the scene).
#include <filesystem>
#include <iostream>

#include "app/cli_checks.h"
#include "app/command.h"
#include "core/error.h"
#include "scene/loader.h"
#include "tasks/seeds.h"

namespace pgb::app {
namespace {

struct SeedsArgs {
  std::string scene, out;
  int count = 14;
  std::uint64_t rng_seed = 1;
};

int runSeeds(const SeedsArgs& a) {
  if (a.count < 1)
    throw InputError("--count: expected an integer >= 1, got " + std::to_string(a.count));
  namespace fs = std::filesystem;
  // A directory given as the file: said before the sampling, not after it.
  std::error_code ec;
  if (!a.out.empty() && fs::is_directory(a.out, ec))
    throw InputError(a.out + ": --out: expected a file to write, got a directory");
  const TaskContext ctx =
      namingFile(a.scene, [&] { return TaskContext(loadScene(a.scene), ContextOptions{}); });
  const SeedSet set = sampleSeeds(ctx, a.count, a.rng_seed);
  const fs::path out =
      a.out.empty() ? fs::path(a.scene).parent_path() / "seeds" / (ctx.scene().name + ".yaml")
                    : fs::path(a.out);
  if (!out.parent_path().empty()) {
    fs::create_directories(out.parent_path(), ec);
    if (ec)
      throw InputError(out.string() + ": --out: cannot create its directory (" + ec.message() +
                       ")");
  }
  // Write to a temporary file first so a failure never leaves a half-written seed file, and
  // no temporary file is left when the rename fails.
  const std::string tmp = out.string() + ".tmp";
  writeSeeds(set, tmp);
  fs::rename(tmp, out, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(out.string() + ": --out: cannot write the seed file (" + ec.message() + ")");
  }
  std::cerr << out.string() << ": " << set.seeds.size() << " seeds (" << set.rejected
            << " samples without a collision-free grasp rejected)\n";
  return kExitOk;
}

const CommandRegistrar kSeedsRegistrar(
    "seeds", "Sample seed trajectories of a scene and write them as YAML",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<SeedsArgs>();
      sub.add_option("scene", a->scene, "scene YAML file")->required();
      sub.add_option("--count", a->count, "number of seeds (default 14)");
      sub.add_option("--rng-seed", a->rng_seed, "master seed (default 1)")
          ->check(nonNegativeInteger());
      sub.add_option("--out", a->out, "output file (default: scenes/seeds/<scene>.yaml)")
          ->check(nonEmptyPath());
      return [a] { return runSeeds(*a); };
    });

}  // namespace
}  // namespace pgb::app
