#include "data/writer_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace balance::data {

namespace {

// /proc/locks lines: "1: FLOCK  ADVISORY  WRITE 1234 08:01:5678 0 EOF" (device in hex).
int flockHolder(dev_t dev, ino_t ino) {
  std::ifstream f("/proc/locks");
  std::string line;
  while (std::getline(f, line)) {
    char kind[16] = {};
    int pid = 0;
    unsigned maj = 0, min = 0;
    unsigned long inode = 0;
    if (std::sscanf(line.c_str(), "%*d: %15s %*s %*s %d %x:%x:%lu", kind, &pid, &maj, &min,
                    &inode) == 5 &&
        std::strcmp(kind, "FLOCK") == 0 && maj == major(dev) && min == minor(dev) && inode == ino &&
        pid > 0) {
      return pid;
    }
  }
  return 0;
}

}  // namespace

WriterLock::WriterLock(const std::string& db_path) {
  fd_ = ::open(db_path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd_ < 0) {
    error_ = std::strerror(errno);
    return;
  }
  struct stat st {};
  if (::fstat(fd_, &st) == 0) {
    dev_ = st.st_dev;
    ino_ = st.st_ino;
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) {
    held_ = true;
    return;
  }
  busy_ = errno == EWOULDBLOCK;
  if (busy_) {
    holder_pid_ = flockHolder(dev_, ino_);
  } else {
    error_ = std::strerror(errno);
  }
  ::close(fd_);
  fd_ = -1;
}

WriterLock::~WriterLock() {
  if (fd_ >= 0) ::close(fd_);
}

bool WriterLock::isFile(const std::string& path) const {
  struct stat st {};
  return held_ && ::stat(path.c_str(), &st) == 0 && st.st_dev == dev_ && st.st_ino == ino_;
}

bool WriterLock::isHeldByOther(const std::string& db_path) {
  const int fd = ::open(db_path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

}  // namespace balance::data
