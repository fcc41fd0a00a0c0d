#include "data/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace balance::data {

mode_t processUmask() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("Umask:", 0) == 0) {
      return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
    }
  }
  return 022;
}

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temp_(path_ + ".partial-XXXXXX") {
  const int fd = ::mkostemp(temp_.data(), O_CLOEXEC);
  if (fd < 0) throw ExportError("cannot write '" + path_ + "': " + std::strerror(errno));
  ::fchmod(fd, 0666 & ~processUmask());  // as fopen would create it (mkstemp makes 0600)
  f_ = ::fdopen(fd, "wb");
  if (f_ == nullptr) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp_.c_str());
    throw ExportError("cannot write '" + path_ + "': " + std::strerror(err));
  }
}

AtomicFile::~AtomicFile() {
  if (f_ != nullptr) {
    std::fclose(f_);
    ::unlink(temp_.c_str());
  }
}

void AtomicFile::commit() {
  std::FILE* f = f_;
  f_ = nullptr;
  bool ok = std::fflush(f) == 0 && std::ferror(f) == 0;
  int err = ok ? 0 : errno;
  if (ok && ::fsync(::fileno(f)) != 0) {
    ok = false;
    err = errno;
  }
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && ::rename(temp_.c_str(), path_.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    ::unlink(temp_.c_str());
    throw ExportError("writing '" + path_ + "' failed (" +
                      (err != 0 ? std::string(std::strerror(err)) : "write error") +
                      "; disk full?): nothing was left under that name");
  }
}

}  // namespace balance::data
