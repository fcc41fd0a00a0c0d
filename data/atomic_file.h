#pragma once
// A file written under a temporary name beside its final one ("<path>.partial-XXXXXX") and
// renamed onto it only when complete: a reader, a crash or a full disk never leaves a partial
// file under the final name (an export that fails leaves the previous file, or none).

#include <sys/types.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace balance::data {

// A file that cannot be written (export: the CLI exits with code 3).
class ExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  // Creates the temporary file. Throws ExportError.
  explicit AtomicFile(std::string path);
  // Without commit(): removes the temporary file.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* file() { return f_; }
  // For a library that writes a file by its name (HDF5, matio): closes file() and returns the
  // temporary file's path, which the library may truncate and write; commit() then syncs and
  // renames it as usual.
  const std::string& handOverPath();
  // Flushes, syncs and closes, then renames onto the final path. Throws ExportError on a
  // write error (a full disk, a file-size limit); the temporary file is removed then.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_;
  std::FILE* f_ = nullptr;
  bool handed_over_ = false;  // written by name, not through f_
};

// The process's umask, read without changing it (umask(2) would race other threads).
mode_t processUmask();

}  // namespace balance::data
