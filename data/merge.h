#pragma once
// balancelab export merge: databases from several lab machines into one.
//
// A session is identified by its uuid (random, made when it began). The same session found
// again (merging a file twice, or a copy of it) is recognised and kept once. A session whose
// uuid is known but whose content differs (a copy taken mid-session) is reported and the
// one already in the target is kept. Two different sessions claiming the same study, subject
// and session number are both kept (nothing is overwritten) and reported, for the lab to
// resolve. A session still being recorded is skipped and reported: merge it once it ended.
// Each session is copied in one transaction, ids renumbered, nothing else changed.

#include <cstdint>
#include <string>
#include <vector>

#include "data/database.h"

namespace balance::data {

struct MergeConflict {
  std::string kind;    // same_claim, same_uuid_different_content, still_running
  std::string source;  // the file the session came from
  std::int64_t source_session_id = 0;
  std::int64_t target_session_id = 0;  // the session it clashes with (0: none)
  std::string uuid, study, subject;
  int session_number = 0;
  std::string detail;  // one line
};

struct MergeReport {
  std::string target;
  int sessions_added = 0;
  int duplicates = 0;  // sessions already in the target, skipped
  std::int64_t trials_added = 0;
  std::int64_t samples_added = 0;
  std::int64_t identifications_added = 0;
  std::vector<MergeConflict> conflicts;
};

// Creates `target` if missing (it may already hold sessions). Each source is recovered
// first if it needs it and may be written. Throws DatabaseError, std::invalid_argument (a
// source that is the target).
MergeReport mergeDatabases(const std::vector<std::string>& sources, const std::string& target,
                           const OpenOptions& options = {});

}  // namespace balance::data
