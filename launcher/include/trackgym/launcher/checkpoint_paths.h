#pragma once
// What users may name where a learner checkpoint is expected (--checkpoint,
// --init-from): one checkpoint-N directory, a checkpoints/ directory, a run
// directory, or its best/. Read the filesystem; thread-safe.

#include <string>

namespace trackgym::launcher {

// The directory of checkpoints `given` names, "" when `given` is one
// checkpoint (it holds a MANIFEST). Throws std::runtime_error when there is
// no complete checkpoint there.
std::string CheckpointDirOf(const std::string& given);

// The checkpoint `given` names: itself, or the newest complete one in the
// directory it names. Throws like CheckpointDirOf.
std::string ResolveCheckpoint(const std::string& given);

// The config.yaml of the run a checkpoint belongs to: the nearest one in
// `checkpoint` or above it. Throws std::runtime_error when there is none.
std::string FindRunConfig(const std::string& checkpoint);

}  // namespace trackgym::launcher
