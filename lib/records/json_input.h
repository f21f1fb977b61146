// Reading JSON input (runs.jsonl lines, summary.json, manifest.json, trajectory files): the
// nesting depth is checked in one pass before nlohmann parses the text, since deeply nested
// input would overflow the stack of the recursive code that handles parsed values.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace pgb::bench {

/// Deepest nesting of arrays and objects accepted in JSON input (records need 4).
inline constexpr int kMaxJsonDepth = 64;

/// Offset of the first '[' or '{' (outside strings) nested deeper than `max_depth`, or nullopt.
std::optional<std::size_t> jsonTooDeepAt(std::string_view text, int max_depth = kMaxJsonDepth);

/// Throws InputError at file:line:column when `text` nests deeper than kMaxJsonDepth. `line`
/// is the line the text starts on (a runs.jsonl record; 1 for a whole file), columns count
/// from the text's start on that line.
void requireJsonDepth(std::string_view text, const std::string& file, int line);

/// Parses a whole JSON file's text: requireJsonDepth, then nlohmann; invalid JSON is an
/// InputError "<file>: invalid JSON: ...".
nlohmann::json parseJsonFile(std::string_view text, const std::string& file);

/// readInputFile(path) (core/input_file.h) and parseJsonFile.
nlohmann::json loadJsonFile(const std::string& path);

}  // namespace pgb::bench
