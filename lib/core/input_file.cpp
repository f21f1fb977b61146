#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>

#include "core/error.h"
#include "core/rng.h"

namespace pgb {
namespace {

std::atomic<std::size_t> g_max_bytes{kDefaultMaxInputBytes};

std::mutex g_hash_mutex;
std::map<std::string, std::uint64_t>& hashes() {
  static std::map<std::string, std::uint64_t> map;
  return map;
}

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw InputError(SourceLocation{path, 0, 0, ""}, message);
}

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string sizeText(std::size_t bytes) {
  if (bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

[[noreturn]] void tooLarge(const std::string& path, const std::string& size) {
  fail(path, "expected an input file of at most " + sizeText(maxInputBytes()) + ", got " + size +
                 " (--max-input-mb raises the bound)");
}

// Closes the descriptor on every way out.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// Opens a regular file for reading; its size in *size.
void openInput(const std::string& path, Fd& f, std::size_t* size) {
  // The type is checked before opening: opening a FIFO would wait for a writer.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR)
      fail(path, "expected a regular file, got nothing (no such file)");
    fail(path, std::string("cannot read the file: ") + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) fail(path, "expected a regular file, got " + kindOf(st.st_mode));
  f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (f.fd < 0) fail(path, std::string("cannot read the file: ") + std::strerror(errno));
  if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode))
    fail(path, "expected a regular file, got " + kindOf(st.st_mode));
  *size = static_cast<std::size_t>(st.st_size);
}

// read(2) with retries after signals; the bytes read, 0 at the end.
std::size_t readSome(const std::string& path, const Fd& f, char* into, std::size_t n) {
  for (;;) {
    const ssize_t got = ::read(f.fd, into, n);
    if (got >= 0) return static_cast<std::size_t>(got);
    if (errno != EINTR) fail(path, std::string("cannot read the file: ") + std::strerror(errno));
  }
}

}  // namespace

std::size_t maxInputBytes() { return g_max_bytes.load(); }

void setMaxInputBytes(std::size_t bytes) { g_max_bytes.store(bytes); }

std::string readInputFile(const std::string& path) {
  Fd f;
  std::size_t size = 0;
  openInput(path, f, &size);
  const std::size_t limit = maxInputBytes();
  if (size > limit) tooLarge(path, std::to_string(size) + " bytes");
  // The size fstat gave, then whatever the file grew by since (within the bound), so that
  // the text takes no more memory than the file.
  std::string text(size, '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const std::size_t n = readSome(path, f, &text[done], text.size() - done);
    if (n == 0) break;
    done += n;
  }
  text.resize(done);
  char more[4096];
  for (std::size_t n; (n = readSome(path, f, more, sizeof more)) > 0;) {
    text.append(more, n);
    if (text.size() > limit) tooLarge(path, "more than " + std::to_string(limit) + " bytes");
  }
  const std::uint64_t h = stableHash(text);
  const std::lock_guard<std::mutex> lock(g_hash_mutex);
  hashes()[path] = h;
  return text;
}

std::size_t readInputLines(
    const std::string& path,
    const std::function<void(int, std::size_t, std::string_view, bool)>& fn) {
  Fd f;
  std::size_t size = 0;
  openInput(path, f, &size);
  const std::size_t limit = maxInputBytes();
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  std::string buffer;       // the bytes read but not yet passed on, from offset `base`
  std::size_t base = 0;     // file offset of buffer[0]
  std::size_t scanned = 0;  // buffer[0, scanned) holds no newline
  int number = 0;
  bool at_end = false;
  while (!at_end) {
    const std::size_t old = buffer.size();
    buffer.resize(old + kChunk);
    const std::size_t n = readSome(path, f, &buffer[old], kChunk);
    buffer.resize(old + n);
    at_end = n == 0;
    std::size_t from = 0;  // start of the current line in buffer
    const auto tooLong = [&] {
      throw InputError(SourceLocation{path, number + 1, 0, ""},
                       "expected a line of at most " + sizeText(limit) +
                           ", got a longer one (--max-input-mb raises the bound)");
    };
    for (std::size_t nl = buffer.find('\n', scanned); nl != std::string::npos;
         nl = buffer.find('\n', from)) {
      if (nl - from > limit) tooLong();
      fn(++number, base + from, std::string_view(buffer).substr(from, nl - from), true);
      from = nl + 1;
    }
    if (buffer.size() - from > limit) tooLong();
    if (at_end && from < buffer.size())
      fn(++number, base + from, std::string_view(buffer).substr(from), false);
    base += from;
    buffer.erase(0, from);
    scanned = buffer.size();
  }
  return base + buffer.size();
}

std::optional<std::uint64_t> inputFileHash(const std::string& path) {
  const std::lock_guard<std::mutex> lock(g_hash_mutex);
  const auto it = hashes().find(path);
  if (it == hashes().end()) return std::nullopt;
  return it->second;
}

}  // namespace pgb
