#pragma once
// Numbered checkpoint directories ("checkpoint-N") inside one directory, as
// the replay server and the learner write them. A checkpoint counts only
// when its completion marker file exists (written last). Thread-safe for
// distinct directories; O(entries).

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace trackgym {

// Complete checkpoints in `dir`, oldest (lowest N) first; empty if none or no `dir`.
std::vector<std::pair<uint64_t, std::string>> CompleteCheckpoints(const std::string& dir,
                                                                  const std::string& marker);

// The newest complete checkpoint's path, "" if none.
std::string NewestCheckpoint(const std::string& dir, const std::string& marker);

// Removes all but the newest `keep` complete checkpoints.
void PruneCheckpoints(const std::string& dir, const std::string& marker, size_t keep);

}  // namespace trackgym
