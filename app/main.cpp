// pregrasp-bench: command-line entry point. Sub-commands live in app/cmd_*.cpp
// and register themselves (app/command.h). Exit codes: core/error.h; a std::logic_error (a
// bug) aborts with a message.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>

#include "app/command.h"
#include "core/error.h"
#include "core/input_file.h"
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
  // Options of every command, given before or after the command's name.
  cli.fallthrough();
  int max_input_mb = static_cast<int>(kDefaultMaxInputBytes >> 20);
  cli.add_option("--max-input-mb", max_input_mb,
                 "largest input file read (scene, seeds, config, sweep, summary, manifest, "
                 "URDF; each line of runs.jsonl), MiB (default 16)")
      ->check(CLI::Range(1, 1 << 20));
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
  setMaxInputBytes(static_cast<std::size_t>(max_input_mb) << 20);
  for (auto& [sub, action] : actions) {
    if (!sub->parsed()) continue;
    try {
      return action();
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::logic_error& e) {
      // A broken invariant is a bug, never a result: stop at once (a batch's records so far
      // are in runs.jsonl) instead of going on.
      std::cerr << "internal error: " << e.what() << " (a bug, not bad input)\n";
      std::abort();
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kExitCheckFailed;
    }
  }
  return kExitOk;
}
