// libFuzzer target for the JSON readers: the input is read as a summary.json (check's
// parseSummary) and as a run log (parseRunLog, every line a runs.jsonl record). Bad input may
// only end in an InputError naming the file; any other exception, a crash (deep nesting once
// overflowed the stack) or a sanitizer report is a finding. scripts/fuzz.sh runs it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "analysis/check.h"
#include "core/error.h"
#include "records/run_log.h"

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "json_readers_fuzz: %s\n", what.c_str());
  std::abort();
}

template <typename F>
void expectInputErrorOnly(const char* file, F read) {
  try {
    read();
  } catch (const pgb::InputError& e) {
    if (e.where().file != file || std::string(e.what()).rfind(std::string(file) + ":", 0) != 0)
      finding("InputError not naming the file: " + std::string(e.what()));
  } catch (const std::exception& e) {
    finding(std::string(file) + ": exception other than InputError: " + e.what());
  } catch (...) {
    finding(std::string(file) + ": exception of unknown type");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  expectInputErrorOnly("summary.json", [&] { pgb::bench::parseSummary(text, "summary.json"); });
  expectInputErrorOnly("runs.jsonl", [&] { pgb::bench::parseRunLog(text, "runs.jsonl"); });
  return 0;
}
