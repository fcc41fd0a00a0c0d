#include "protocols/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string_view>

namespace balance::protocols {

namespace {

std::string megabytes(std::size_t bytes) {
  return std::to_string(bytes / (1024 * 1024)) + " MiB";
}

}  // namespace

TextFile readTextFile(const std::string& path, std::size_t max_bytes, const std::string& kind) {
  TextFile r;
  // O_NONBLOCK: opening a pipe must not wait for a writer (it is refused below).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    r.problem = errno == ENOENT
                    ? "cannot read the file: no such file (is the path right?)"
                    : "cannot read the file (" + std::string(std::strerror(errno)) + ")";
    return r;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    r.problem = "cannot read the file (" + std::string(std::strerror(errno)) + ")";
  } else if (S_ISDIR(st.st_mode)) {
    r.problem = "is a folder, not a file: give the path of the " + kind;
  } else if (!S_ISREG(st.st_mode)) {
    r.problem = "not a regular file (a device, a pipe or a socket): give the path of the " + kind;
  } else if (static_cast<std::size_t>(st.st_size) > max_bytes) {
    r.problem = "is " + std::to_string(st.st_size) + " bytes (the limit for the " + kind + " is " +
                megabytes(max_bytes) + "): is it the right file?";
  }
  if (!r.problem.empty()) {
    ::close(fd);
    return r;
  }
  r.text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  for (;;) {
    if (got == r.text.size()) {
      if (got >= max_bytes) break;  // it grew while being read: read no further
      r.text.resize(std::min(max_bytes, got + 4096));
    }
    const ssize_t n = ::read(fd, r.text.data() + got, r.text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      r.problem = "cannot read the file (" + std::string(std::strerror(errno)) + ")";
      break;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  r.text.resize(got);
  return r;
}

std::string_view withoutByteOrderMark(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  return text.substr(0, kBom.size()) == kBom ? text.substr(kBom.size()) : text;
}

}  // namespace balance::protocols
