#pragma once
// One writing balancelab process per database file. The writer holds an exclusive flock(2)
// on the database file itself for as long as it has the database open; the kernel releases
// it when the process ends, however it ends (SIGKILL included). So a session row still marked
// "running" while nobody holds the lock was left by a process that died, and recovery may mark
// it interrupted; while the lock is held, "running" means running.
//
// The lock belongs to the file (its device and inode), not to a path: a symbolic link or a
// hard link to the database, or a path spelled differently, meets the same lock. (An earlier
// version locked "<db>.lock" beside the path, which a link or a deleted lock file got round.)
//
// flock, not a POSIX record lock (fcntl): SQLite takes fcntl locks on the same file, and
// closing any descriptor of a file drops every fcntl lock the process holds on it. flock
// locks are separate from fcntl locks on Linux and belong to our own open file description,
// so neither set disturbs the other. The descriptor is opened read-only, so a read-only
// file (an archive) can be locked too.

#include <sys/types.h>
#include <string>

namespace balance::data {

class WriterLock {
 public:
  // Opens db_path (following links) and tries to take the exclusive lock without waiting.
  // held() tells whether it was taken; busy() whether another process holds it; error()
  // why the file could not be opened.
  explicit WriterLock(const std::string& db_path);
  ~WriterLock();
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

  bool held() const { return held_; }
  bool busy() const { return busy_; }
  const std::string& error() const { return error_; }
  // The pid of the process holding the lock (from /proc/locks; 0 if unknown).
  int holderPid() const { return holder_pid_; }
  // Whether `path` names the locked file now (same device and inode): a check that the file
  // SQLite opened by path is the one locked.
  bool isFile(const std::string& path) const;

  // Whether a live process holds the writer lock on db_path (without taking it).
  static bool isHeldByOther(const std::string& db_path);

 private:
  int fd_ = -1;
  bool held_ = false;
  bool busy_ = false;
  int holder_pid_ = 0;
  dev_t dev_ = 0;
  ino_t ino_ = 0;
  std::string error_;
};

}  // namespace balance::data
