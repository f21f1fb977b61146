#include "records/json_input.h"

#include "core/error.h"
#include "core/input_file.h"

namespace pgb::bench {

std::optional<std::size_t> jsonTooDeepAt(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character cannot end the string
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;  // unbalanced brackets are the parser's to report
    }
  }
  return std::nullopt;
}

void requireJsonDepth(std::string_view text, const std::string& file, int line) {
  const std::optional<std::size_t> at = jsonTooDeepAt(text);
  if (!at) return;
  int column = 1;
  for (std::size_t i = 0; i < *at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  throw InputError(SourceLocation{file, line, column, ""}, "expected JSON nested at most " +
                                                               std::to_string(kMaxJsonDepth) +
                                                               " levels deep, got deeper nesting");
}

nlohmann::json parseJsonFile(std::string_view text, const std::string& file) {
  requireJsonDepth(text, file, 1);
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double's range (1e999)
    throw InputError(SourceLocation{file, 0, 0, ""}, std::string("invalid JSON: ") + e.what());
  }
}

nlohmann::json loadJsonFile(const std::string& path) {
  return parseJsonFile(readInputFile(path), path);
}

}  // namespace pgb::bench
