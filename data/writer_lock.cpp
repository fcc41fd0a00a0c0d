#include "data/writer_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace balance::data {

namespace {

int readPid(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof(buf) - 1, 0);
  return n > 0 ? std::atoi(buf) : 0;
}

}  // namespace

WriterLock::WriterLock(const std::string& db_path) : path_(db_path + ".lock") {
  // A lock file unlinked by its previous holder between our open and our flock would be a
  // lock nobody else can see: after locking, check that the path still names our file.
  for (int attempt = 0; attempt < 16; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      error_ = path_ + ": " + std::strerror(errno);
      return;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      busy_ = errno == EWOULDBLOCK;
      if (!busy_) error_ = path_ + ": " + std::strerror(errno);
      holder_pid_ = readPid(fd);
      ::close(fd);
      return;
    }
    struct stat by_fd {};
    struct stat by_path {};
    if (::fstat(fd, &by_fd) == 0 && ::stat(path_.c_str(), &by_path) == 0 &&
        by_fd.st_ino == by_path.st_ino && by_fd.st_dev == by_path.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) == 0) {
        [[maybe_unused]] const ssize_t n = ::pwrite(fd, pid.data(), pid.size(), 0);
      }
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  error_ = path_ + ": the lock file keeps being replaced";
}

WriterLock::~WriterLock() {
  if (fd_ >= 0) {
    // Unlink while still holding the lock, so nobody can lock the file we are removing.
    ::unlink(path_.c_str());
    ::close(fd_);
  }
}

bool WriterLock::isHeldByOther(const std::string& db_path) {
  const std::string path = db_path + ".lock";
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

}  // namespace balance::data
