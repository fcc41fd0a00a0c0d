#pragma once
// One writing balancelab process per database file. The writer holds an exclusive flock(2)
// on "<db>.lock" for as long as it has the database open; the kernel releases it when the
// process ends, however it ends (SIGKILL included). So a session row still marked "running"
// while nobody holds the lock was left by a process that died, and recovery may mark it
// interrupted; while the lock is held, "running" means running.
//
// A separate lock file, not a lock on the database file itself: closing any descriptor of a
// file drops every POSIX record lock the process holds on it, which would silently release
// SQLite's own locks.

#include <string>

namespace balance::data {

class WriterLock {
 public:
  // Tries to take the lock without waiting. held() tells whether it was taken; when the lock
  // file cannot be created (read-only directory) error() says why.
  explicit WriterLock(const std::string& db_path);
  ~WriterLock();
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

  bool held() const { return fd_ >= 0; }
  // Another process holds it.
  bool busy() const { return busy_; }
  const std::string& error() const { return error_; }
  // The pid written in the lock file by its holder (0 if unknown).
  int holderPid() const { return holder_pid_; }

  // Whether a live process holds the lock on db_path (without taking it).
  static bool isHeldByOther(const std::string& db_path);

 private:
  std::string path_;
  int fd_ = -1;
  bool busy_ = false;
  int holder_pid_ = 0;
  std::string error_;
};

}  // namespace balance::data
