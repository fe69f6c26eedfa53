#pragma once
// Files and directories written so that a crash, a kill or a full disk
// never leaves a half-written one where a reader looks: every byte is
// written with write(2) and checked, the descriptor closed and checked, the
// data fsync'ed before it is renamed into place, the directory fsync'ed
// after. The one way TrackGym writes a file that something reads back.
//
// Blocking (disk I/O). Thread-safe for distinct paths. Errors are kInternal
// naming the path and the system's reason (e.g. "No space left on device").

#include <string>
#include <string_view>

#include "trackgym/common/status.h"

namespace trackgym {

// Writes `bytes` to `path` (replacing it) and fsyncs it. On failure the
// partial file is removed.
Status WriteFileDurably(const std::string& path, std::string_view bytes);

// WriteFileDurably to `path`.tmp, then renames it onto `path`: readers see
// the old file or the new one, never part of one. On failure `path` is
// unchanged and the temporary file removed.
Status ReplaceFileAtomically(const std::string& path, std::string_view bytes);

// Renames the finished directory `tmp` onto `final_dir` (an older one there
// is removed first) and fsyncs the parent. On failure `tmp` is removed.
Status PublishDirectory(const std::string& tmp, const std::string& final_dir);

// fsync(2) of a file or a directory; silently nothing if it cannot be opened.
void SyncPath(const std::string& path);

}  // namespace trackgym
