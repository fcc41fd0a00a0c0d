#include "data/database_create.h"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "data/atomic_file.h"
#include "data/database.h"
#include "data/schema_sql.h"

namespace balance::data {

namespace {

constexpr const char* kTempInfix = ".creating-";

void createSchema(Db& db) {
  Transaction tx(db);
  db.exec(kSchemaSql, "creating the schema");
  db.exec(kIdentificationsSql, "creating the schema");
  db.exec(kReactionSql, "creating the schema");
  db.exec("PRAGMA application_id = " + std::to_string(kApplicationId), "creating the schema");
  db.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion), "creating the schema");
  Statement info(db, "INSERT INTO store_info (key, value) VALUES ('created_utc', ?1)");
  info.bind(1, utcNow()).run("creating the schema");
  tx.commit("creating the schema");
}

// Temporary files of creators that died (nobody holds their lock any more).
void removeAbandoned(const std::string& path) {
  const std::string folder = folderOf(path);
  const std::string base =
      path.substr(path.rfind('/') == std::string::npos ? 0 : path.rfind('/') + 1);
  const std::string prefix = base + kTempInfix;
  DIR* d = ::opendir(folder.c_str());
  if (d == nullptr) return;
  std::vector<std::string> stale;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name.rfind(prefix, 0) != 0 || name.find('-', prefix.size()) != std::string::npos) continue;
    const std::string full = folder + "/" + name;
    const int fd = ::open(full.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) stale.push_back(full);
    ::close(fd);
  }
  ::closedir(d);
  for (const std::string& f : stale) {
    ::unlink(f.c_str());
    ::unlink((f + "-journal").c_str());
  }
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw DatabaseError(path + ": cannot create the database (" + what + ": " + std::strerror(err) +
                      "): the folder must exist and be writable, with free space");
}

// Puts the finished file at `path` unless something is there already (false then).
bool placeFile(const std::string& temp, const std::string& path) {
  if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) == 0) {
    return true;
  }
  if (errno == EEXIST) return false;
  if (errno != EINVAL && errno != ENOSYS) fail(path, "renaming the new file", errno);
  // A file system without RENAME_NOREPLACE: a hard link fails on an existing name too.
  if (::link(temp.c_str(), path.c_str()) == 0) {
    ::unlink(temp.c_str());
    return true;
  }
  if (errno == EEXIST) return false;
  // No hard links either (e.g. FAT): a plain rename; only a creator racing us could lose.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return false;
  if (::rename(temp.c_str(), path.c_str()) != 0) fail(path, "renaming the new file", errno);
  return true;
}

}  // namespace

std::string folderOf(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

void createDatabaseFile(const std::string& path) {
  removeAbandoned(path);
  std::string temp = path + kTempInfix + "XXXXXX";
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0) fail(path, "creating a file in " + folderOf(path), errno);
  // Others can tell a live creation from an abandoned one by this lock.
  ::flock(fd, LOCK_EX);
  ::fchmod(fd, 0666 & ~processUmask());  // as SQLite would create it (mkstemp makes 0600)
  bool placed = false;
  try {
    {
      Db db(temp, false, false);
      // A scratch file: no journal (a failure discards it), durability by fsync below.
      db.exec("PRAGMA journal_mode = OFF", "creating the schema");
      db.exec("PRAGMA synchronous = OFF", "creating the schema");
      createSchema(db);
    }
    if (::fsync(fd) != 0) fail(path, "writing the new file", errno);
    placed = placeFile(temp, path);
  } catch (...) {
    ::unlink(temp.c_str());
    ::close(fd);
    throw;
  }
  if (!placed) ::unlink(temp.c_str());  // another process created it first: use theirs
  const int dir = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);  // the new name survives a power cut
    ::close(dir);
  }
  ::close(fd);
}

}  // namespace balance::data
