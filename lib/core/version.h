// The tool's version and the git revision it was built from (recorded in every run
// manifest). Defined in a file generated at configure time, so a new commit only
// recompiles that file.
#pragma once

namespace pgb {
const char* toolVersion();
const char* gitSha();
}  // namespace pgb
