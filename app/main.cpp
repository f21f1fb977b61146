// pregrasp-bench: command-line entry point. Sub-commands live in app/cmd_*.cpp.
#include <CLI/CLI.hpp>
#include <iostream>

#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"pregrasp-bench: pregrasp manipulation as trajectory optimisation"};
  app.set_version_flag("--version", std::string(PGB_VERSION) + " (" + PGB_GIT_SHA + ")");
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : pgb::kExitBadInput;
  }
  return pgb::kExitOk;
}
