// The bundled book_01 scene's task context, built once per test binary.
#pragma once

#include <string>

#include "scene/loader.h"
#include "tasks/context.h"

namespace pgb::testing {

inline const TaskContext& bookContext() {
  static const TaskContext ctx(loadScene(std::string(PGB_SOURCE_DIR) + "/scenes/book_01.yaml"),
                               ContextOptions{});
  return ctx;
}

}  // namespace pgb::testing
