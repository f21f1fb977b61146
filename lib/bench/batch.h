// A batch: every algorithm of the options on every case (scene, seed) of the scenes, run
// sequentially in a fixed order (scene, seed, algorithm), each record appended to the run
// log as soon as it is finished. A failed run is recorded with its status and the batch
// goes on. Runs whose key is already in the log are not repeated (resume).
#pragma once

#include <ostream>
#include <vector>

#include "bench/algorithms.h"
#include "bench/run_log.h"

namespace pgb::bench {

/// Runs the batch; returns the records of this call (run or found in the log). With
/// `progress`, one line per run: scene, seed, algorithm, status, cost, time.
std::vector<RunRecord> runBatch(std::vector<SceneSetup*> scenes, const RunnerOptions& options,
                                Protocol protocol, RunLog& log, std::ostream* progress = nullptr);

/// The progress line of a record.
std::string progressLine(const RunRecord& r);

}  // namespace pgb::bench
