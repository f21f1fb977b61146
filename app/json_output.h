// Writing a command's JSON result: to stdout, or to a file replaced atomically
// (written beside it, then renamed) so a failure never leaves half a file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace pgb::app {

/// Writes j (indented) to `path`, or to stdout when path is empty. Throws InputError when
/// the file cannot be written.
void writeJson(const nlohmann::json& j, const std::string& path);

}  // namespace pgb::app
