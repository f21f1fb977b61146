// Parameter sweeps (`pregrasp-bench sweep SWEEP.yaml`): the cartesian product of lists of
// values of runner options, each point run as a batch of its own. A sweep file:
//
//   scenes: [../scenes/book_01.yaml, '../scenes/book_0[2-3].yaml']  # globs, relative to this file
//   config: book.yaml            # base runner options (relative to this file); default: built-in
//   protocol: single             # single | equal_iterations | alpha_sweep
//   grid:                        # option -> values; dotted keys reach into chomp and drill
//     alpha: [0.25, 0.75]
//     chomp.lambda: [50, 100]    # (drill scenes: drill.beta_f, drill.chomp.lambda, ...)
//
// gives four points in file order (the last key varies fastest). Every value is checked when
// the file is read, as the config reader would check it, with the sweep file's line and
// column. The points' options differ, so their run keys differ and one run directory per
// point keeps each summary to one configuration.
#pragma once

#include <string>
#include <vector>

#include "records/record.h"
#include "records/runner_options.h"

namespace pgb::bench {

struct SweepPoint {
  /// "alpha=0.25,chomp.lambda=50": the overrides, in grid order.
  std::string name;
  /// File-system safe form of the name, the point's run directory under the sweep's.
  std::string dir;
  /// (dotted key, value as written) per grid key.
  std::vector<std::pair<std::string, std::string>> overrides;
  RunnerOptions options;
};

struct SweepSpec {
  std::string file;
  std::vector<std::string> scenes;  ///< scene files, sorted per pattern, duplicates dropped
  std::string config;               ///< base config file; empty: built-in defaults
  Protocol protocol = Protocol::Single;
  std::vector<SweepPoint> points;
};

/// Reads and checks a sweep file. Unknown keys, bad values, a pattern matching no scene
/// file, an empty or repeated grid list: InputError naming file:line:col and the key.
SweepSpec loadSweep(const std::string& path);

/// The run-option keys a grid may vary: the config's top-level keys except `chomp` and
/// `drill`, `chomp.<key>` for each CHOMP key, `drill.<key>` for each key of the drill map but
/// `chomp`, and `drill.chomp.<key>`.
std::vector<std::string> sweepableKeys();

}  // namespace pgb::bench
