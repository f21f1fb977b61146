// Errors a user can act on: bad input names the file, line, column and key
// path; results of algorithms use status enums instead (see chomp/, push/).
#pragma once

#include <stdexcept>
#include <string>

namespace pgb {

/// Documented process exit codes (README "Exit codes").
enum ExitCode : int {
  kExitOk = 0,
  kExitCheckFailed = 1,  ///< a check or regression failed
  kExitBadInput = 2,     ///< bad input file or command-line usage
  kExitInterrupted = 130,
};

/// Where in an input file a value came from. line/column count from 1; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  ///< key path, e.g. "world.collision_objects[2].primitives[0].dimensions"

  /// "file:line:column: key" with the unknown parts left out.
  std::string str() const;
};

/// Thrown for any malformed user input (scene, seed, config or sweep file, CLI value).
/// Text with every control byte but the line break (below 0x20, and 0x7f) written as \xNN:
/// input quoted in a message (a binary file's bytes) can neither cut it at a NUL nor break the
/// terminal; a message of several lines keeps them.
std::string printable(const std::string& text);

/// A well-formed input whose world leaves the task impossible (every graspable pose of the
/// surface blocked, an object inside the robot's fixed links): a finding about the world,
/// exit code 1, not bad input (2). The message names what blocks it; printable().
class WorldError : public std::runtime_error {
 public:
  explicit WorldError(const std::string& message);
};

/// what() is the full message: "<file>:<line>:<col>: <key>: <message>", printable().
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  explicit InputError(const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

/// Runs f() and returns what it returns. An InputError that names a key but no file (one
/// about a section of a scene, found after loading, e.g. the distance field's of
/// world.collision_objects) is thrown again naming `file`.
template <typename F>
decltype(auto) namingFile(const std::string& file, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    if (!e.where().file.empty() || e.where().key.empty()) throw;
    SourceLocation where = e.where();
    where.file = file;
    throw InputError(where, e.message());
  }
}

}  // namespace pgb
