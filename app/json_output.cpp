#include "app/json_output.h"

#include <cstdio>
#include <fstream>
#include <iostream>

#include "core/error.h"

namespace pgb::app {

void writeJson(const nlohmann::json& j, const std::string& path) {
  const std::string text = j.dump(2) + "\n";
  if (path.empty()) {
    std::cout << text;
    return;
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!(f << text))
      throw InputError(SourceLocation{path, 0, 0, ""}, "cannot write the output file");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw InputError(SourceLocation{path, 0, 0, ""}, "cannot write the output file");
}

}  // namespace pgb::app
