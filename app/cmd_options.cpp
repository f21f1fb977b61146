// `pregrasp-bench options`: the config's option tables (the top level, chomp, ompl, drill,
// push, push_arm, context and its spheres, sdf and ik maps) as Markdown: key, type, unit,
// default, allowed values, meaning.
// The tables are the ones the config reader, the records' echo and validate() are made from.
#include <iostream>

#include "app/command.h"
#include "records/option_io.h"
#include "records/runner_options.h"

namespace pgb::app {
namespace {

int runOptions() {
  using bench::markdownTable;
  const bench::RunnerOptions d;
  std::cout << "## top level\n\n"
            << markdownTable(d, bench::RunnerOptions::fields(), "")
            << "\n`algorithms`: list of algorithm names; `alphas`: list of distinct numbers in [0, "
               "1].\n\n## chomp (and drill.chomp)\n\n"
            << markdownTable(d.chomp, ChompOptions::fields(), "chomp.")
            << "\n`chomp.smoothness`: velocity or acceleration.\n\n## ompl\n\n"
            << markdownTable(d.ompl, bench::OmplOptions::fields(), "ompl.") << "\n## drill\n\n"
            << markdownTable(d.drill, bench::DrillSettings::fields(), "drill.")
            << "\n`drill.beta_f`, `drill.beta_d`: a number >= 0 or a list of distinct ones; "
               "`drill.sweep`: a label.\n\n";
  std::cout << "## push\n\n" << markdownTable(d.push, PushOptions::fields(), "push.") << "\n";
  std::cout << "## push_arm\n\n"
            << markdownTable(d.push_arm, PushArmOptions::fields(), "push_arm.") << "\n";
  std::cout << "## context\n\n"
            << markdownTable(d.context, ContextOptions::fields(), "context.")
            << "\n`context.surface`: graspable or reachable, the kind of a computed constraint "
               "surface (scenes/README.md, constraint.surface); unset: the scene's own.\n\n"
            << markdownTable(d.context.spheres, SphereOptions::fields(), "context.spheres.") << "\n"
            << markdownTable(d.context.sdf, SdfOptions::fields(), "context.sdf.") << "\n"
            << markdownTable(d.context.ik, IkOptions::fields(), "context.ik.");
  return kExitOk;
}

const CommandRegistrar kOptionsRegistrar(
    "options", "Every key of a runner config as Markdown tables (unit, default, bounds, meaning)",
    [](CLI::App&) -> std::function<int()> { return [] { return runOptions(); }; });

}  // namespace
}  // namespace pgb::app
