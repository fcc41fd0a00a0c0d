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
  if (f_ != nullptr) std::fclose(f_);
  if (f_ != nullptr || handed_over_) ::unlink(temp_.c_str());
}

const std::string& AtomicFile::handOverPath() {
  if (f_ != nullptr) std::fclose(f_);
  f_ = nullptr;
  handed_over_ = true;
  return temp_;
}

namespace {

// Flushes, syncs and closes a file written through f, or syncs one written by name at `temp`
// (f null); false with err set on failure.
bool syncAndClose(std::FILE* f, const std::string& temp, int& err) {
  if (f == nullptr) {
    const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
    bool ok = fd >= 0 && ::fsync(fd) == 0;
    err = ok ? 0 : errno;
    if (fd >= 0) ::close(fd);
    return ok;
  }
  bool ok = std::fflush(f) == 0 && std::ferror(f) == 0;
  err = ok ? 0 : errno;
  if (ok && ::fsync(::fileno(f)) != 0) {
    ok = false;
    err = errno;
  }
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  return ok;
}

}  // namespace

void AtomicFile::commit() {
  std::FILE* f = f_;
  f_ = nullptr;
  handed_over_ = false;
  int err = 0;
  bool ok = syncAndClose(f, temp_, err);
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
