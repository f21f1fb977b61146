// What `run` and `sweep` share: the batch request and its execution (batch/execute.h), and
// the parsing of the batch flags --jobs and --shard.
#pragma once

#include <optional>
#include <string>

#include "batch/execute.h"

namespace pgb::app {

using bench::BatchRequest;
using bench::executeBatch;

/// The worker threads of a --jobs value: N >= 1 itself, not given the number of cores;
/// InputError for N < 1.
int jobsFromFlag(std::optional<int> jobs);
/// The shard of a --shard value ("I/N", I from 0); an empty value is the whole batch.
/// InputError when malformed.
bench::Shard shardFromFlag(const std::string& text);

}  // namespace pgb::app
