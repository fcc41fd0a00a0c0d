#pragma once
// Before a writer appends to an existing database: is the file sound where the writer will
// touch it? A damaged file (a bad sector, bytes written over by another program) that a
// writer appends to mixes new sessions into a file whose old ones may be lost; better to
// refuse it before the session starts, and let `export check` and a restored copy deal
// with it.
//
// The check costs little on a large file: up to kFullCheckBytes the whole file is checked
// (PRAGMA quick_check: every page's structure, the free list); beyond, every table but the
// two bulk ones (samples, frames) is checked whole, and those two along the pages an append
// touches (their rightmost path), so damage to old samples of a very large file is left to
// `export check`, which reads everything. Internal to data/ (data/database.cpp).

#include <cstdint>

#include "data/sqlite_db.h"

namespace balance::data {

// Files up to this size are checked whole (quick_check reads them in ~0.1-0.3 s here).
inline constexpr std::int64_t kFullCheckBytes = std::int64_t{256} << 20;

// Throws DatabaseError naming the first problem found.
void checkBeforeWriting(Db& db);

}  // namespace balance::data
