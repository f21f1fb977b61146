// Progress of a batch on stderr: on a terminal one bar line redrawn in place (done/total,
// successes, elapsed time, ETA), otherwise a plain line every `every_runs` runs or
// `every_s` seconds, whichever comes first.
#pragma once

#include <ostream>
#include <string>

#include "batch/batch.h"

namespace pgb::bench {

/// "1:05:09", "3:07" or "12 s" (h:mm:ss above an hour, m:ss above a minute).
std::string formatDuration(double seconds);

/// Estimated time left from the runs made so far (those found in the log excluded);
/// negative when not known yet.
double etaSeconds(const BatchProgress& p);

/// "120/504 runs, 33 successful, 1:23 elapsed, ETA 2:10" (plus the runs found in the log).
std::string progressText(const BatchProgress& p);

class ProgressReporter {
 public:
  ProgressReporter(std::ostream& out, bool terminal, int every_runs = 10, double every_s = 10.0);
  /// Called with each record's counts (BatchOptions::progress).
  void update(const BatchProgress& p);
  /// Ends the bar line (terminal), so that what follows starts on a line of its own.
  void finish();

 private:
  std::ostream& out_;
  bool terminal_;
  int every_runs_;
  double every_s_;
  int last_runs_ = 0;
  double last_s_ = -1e9;
  bool drawn_ = false;
};

}  // namespace pgb::bench
