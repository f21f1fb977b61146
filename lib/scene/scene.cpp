#include "scene/scene.h"

namespace pgb {

const char* toString(TaskType t) {
  switch (t) {
    case TaskType::Book:
      return "book";
    case TaskType::Drill:
      return "drill";
  }
  return "?";
}

}  // namespace pgb
