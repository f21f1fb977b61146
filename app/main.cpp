// pregrasp-bench: command-line entry point. Sub-commands live in app/cmd_*.cpp
// and register themselves (app/command.h). Exit codes: core/error.h.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <string>

#include "app/command.h"
#include "core/error.h"
#include "core/version.h"

namespace pgb::app {
std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> registry;
  return registry;
}
}  // namespace pgb::app

int main(int argc, char** argv) {
  using namespace pgb;
  CLI::App cli{"pregrasp-bench: pregrasp manipulation as trajectory optimisation"};
  cli.set_version_flag("--version", std::string(toolVersion()) + " (" + gitSha() + ")");
  cli.require_subcommand(1);
  auto& registry = app::commandRegistry();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  for (auto& entry : registry) {
    CLI::App* sub = cli.add_subcommand(entry.name, entry.description);
    actions.emplace_back(sub, entry.setup(*sub));
  }
  // CLI11 would only say "A subcommand is required" for a misspelt command.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string name = argv[1];
    std::string names;
    bool known = false;
    for (const auto& entry : registry) {
      known = known || entry.name == name;
      names += (names.empty() ? "" : ", ") + entry.name;
    }
    if (!known) {
      std::cerr << "error: unknown command '" << name << "' (commands: " << names << ")\n"
                << "Run with --help for more information.\n";
      return kExitBadInput;
    }
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }
  for (auto& [sub, action] : actions) {
    if (!sub->parsed()) continue;
    try {
      return action();
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kExitCheckFailed;
    }
  }
  return kExitOk;
}
