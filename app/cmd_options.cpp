// `pregrasp-bench options`: the config's option tables (push, push_arm, context and its
// spheres, sdf and ik maps) as Markdown: key, type, unit, default, allowed values, meaning.
// The tables are the ones the config reader, the records' echo and validate() are made from.
#include <iostream>

#include "app/command.h"
#include "bench/option_io.h"
#include "bench/runner_options.h"

namespace pgb::app {
namespace {

int runOptions() {
  using bench::markdownTable;
  const bench::RunnerOptions d;
  std::cout << "## push\n\n" << markdownTable(d.push, PushOptions::fields(), "push.") << "\n";
  std::cout << "## push_arm\n\n"
            << markdownTable(d.push_arm, PushArmOptions::fields(), "push_arm.") << "\n";
  std::cout << "## context\n\n"
            << markdownTable(d.context, ContextOptions::fields(), "context.") << "\n"
            << markdownTable(d.context.spheres, SphereOptions::fields(), "context.spheres.") << "\n"
            << markdownTable(d.context.sdf, SdfOptions::fields(), "context.sdf.") << "\n"
            << markdownTable(d.context.ik, IkOptions::fields(), "context.ik.");
  return kExitOk;
}

const CommandRegistrar kRegistrar(
    "options", "The config's push, push_arm and context options as Markdown tables",
    [](CLI::App&) -> std::function<int()> { return [] { return runOptions(); }; });

}  // namespace
}  // namespace pgb::app
