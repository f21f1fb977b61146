// Reading input files (scenes, seeds, configs, sweeps, tolerances, run logs, summaries,
// manifests): each must be a regular file no larger than a bound, and is read once. The
// hash of the bytes read is remembered, so a manifest can name the content that was used
// rather than what the file holds when the manifest is written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace pgb {

/// Default bound on the size of an input file: 16 MiB.
inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{16} << 20;

/// The bound readInputFile() applies (process-wide; `--max-input-mb` sets it).
std::size_t maxInputBytes();
void setMaxInputBytes(std::size_t bytes);

/// The whole file at `path`. InputError naming the file when it does not exist, is a
/// directory or another non-regular file (a device, a FIFO), cannot be read, or is larger than
/// maxInputBytes(). The file is opened once and read to its end with one bound: a file that
/// grows while being read is refused too. Records stableHash() of the bytes for
/// inputFileHash(path).
std::string readInputFile(const std::string& path);

/// Reads a file of lines (runs.jsonl) in pieces, so that its size is not bounded, only each
/// line's: calls fn(number, offset, line, has_newline) for every line in order, with the
/// 1-based line number, the byte offset of its first character and its text without the
/// newline (a last line without one has has_newline false). The same checks as
/// readInputFile(), but the bound applies to each line. Returns the file's length in bytes.
std::size_t readInputLines(const std::string& path,
                           const std::function<void(int number, std::size_t offset,
                                                    std::string_view line, bool has_newline)>& fn);

/// stableHash() of the bytes readInputFile(path) last returned; nullopt when it has not read
/// `path` (the string as given).
std::optional<std::uint64_t> inputFileHash(const std::string& path);

}  // namespace pgb
