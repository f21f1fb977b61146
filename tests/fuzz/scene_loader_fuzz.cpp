// libFuzzer target for the strict scene loader (scene/loader.h). Bad input may only
// end in an InputError whose message names the file, line and column; any other
// exception, a crash or a sanitizer report is a finding. scripts/fuzz.sh runs it.
//
// Relative URDF and world file paths resolve against tests/scene/bad/ (so the bad-scene
// files work as seeds as they are; scripts/fuzz.sh points the bundled scenes' URDFs there).
// An error in an included world file names that file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "scene/loader.h"

namespace {

const char* const kFile = "fuzz.yaml";

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "scene_loader_fuzz: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    pgb::parseScene(text, kFile, PGB_SOURCE_DIR "/tests/scene/bad");
  } catch (const pgb::InputError& e) {
    // The scene itself, or a world file it includes (found on disk).
    const pgb::SourceLocation& at = e.where();
    const std::string prefix = at.file + ":";
    std::error_code ec;
    const bool named = at.file == kFile || std::filesystem::is_regular_file(at.file, ec);
    if (!named || std::string(e.what()).rfind(prefix, 0) != 0) {
      finding("InputError not naming the file: " + std::string(e.what()));
    }
    if (at.line < 1 || at.column < 1) {
      finding("InputError without line and column: " + std::string(e.what()));
    }
  } catch (const std::exception& e) {
    finding(std::string("exception other than InputError: ") + e.what());
  } catch (...) {
    finding("exception of unknown type");
  }
  return 0;
}
