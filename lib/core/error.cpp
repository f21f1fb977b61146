#include "core/error.h"

namespace pgb {

std::string SourceLocation::str() const {
  std::string s = file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  if (!key.empty()) s += (s.empty() ? "" : ": ") + key;
  return s;
}

std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c >= 0x20 && c != 0x7f) || c == '\n') {
      // Printable ASCII, the bytes of UTF-8 sequences as they are, and line breaks (the
      // tool's messages list differences one per line).
      out += ch;
    } else {
      static const char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    }
  }
  return out;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(printable(where.str().empty() ? message : where.str() + ": " + message)),
      where_(std::move(where)),
      message_(printable(message)) {}

WorldError::WorldError(const std::string& message) : std::runtime_error(printable(message)) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(printable(message)), message_(printable(message)) {}

}  // namespace pgb
