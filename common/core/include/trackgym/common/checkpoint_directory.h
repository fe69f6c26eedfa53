#pragma once
// Numbered checkpoint directories ("checkpoint-N") inside one directory, as
// the replay server and the learner write them. A checkpoint counts only
// when its completion marker file exists (written last). Thread-safe for
// distinct directories; O(entries).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "trackgym/common/status.h"

namespace trackgym {

// Complete checkpoints in `dir`, oldest (lowest N) first; empty if none or no `dir`.
std::vector<std::pair<uint64_t, std::string>> CompleteCheckpoints(const std::string& dir,
                                                                  const std::string& marker);

// The newest complete checkpoint's path, "" if none.
std::string NewestCheckpoint(const std::string& dir, const std::string& marker);

// Offers the complete checkpoints of `dir` to `load`, newest first, until it
// accepts one, and returns that one's path; each refused one is logged as a
// warning naming it and why (a damaged checkpoint costs one period, not the
// run). "" when none loads, with the last refusal in `*last_error` (if given).
std::string LoadNewestCheckpoint(const std::string& dir, const std::string& marker,
                                 const std::function<Status(const std::string&)>& load, Status* last_error = nullptr);

// Removes all but the newest `keep` complete checkpoints.
void PruneCheckpoints(const std::string& dir, const std::string& marker, size_t keep);

}  // namespace trackgym
