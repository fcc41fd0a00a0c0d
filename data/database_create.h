#pragma once
// Creating a new balancelab database file so that the path never names a half-made one: the
// schema is built in a temporary file in the same folder ("<db>.creating-XXXXXX", locked by
// its creator while it builds) and renamed onto the path only when complete. A process killed
// while creating leaves either no database or a whole one, never an empty or partial file; its
// temporary file is removed by the next creation in that folder (its lock is gone).
// Internal to data/ (data/database.cpp).

#include <string>

namespace balance::data {

// Creates `path` with the current schema unless another process creates it first (then
// leaves theirs). Throws DatabaseError (a folder that cannot be written, a full disk).
void createDatabaseFile(const std::string& path);

// The folder a path is in ("." for a bare name).
std::string folderOf(const std::string& path);

}  // namespace balance::data
