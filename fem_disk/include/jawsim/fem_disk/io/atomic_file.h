#pragma once
/// @file
/// Atomic file output: write to a temporary name next to the target, rename when complete, so
/// that a crash or a failed write never leaves a half-written file under the target's name.

#include <fstream>
#include <ostream>
#include <string>

namespace jawsim::fem {

/// Writes one file atomically. The data go to `path + ".tmp-<pid>-<n>"` (same directory, hence
/// the same file system, so the final rename is atomic; `<n>` is a process-wide sequence number,
/// so two writers of one path never share a temporary); `commit()` syncs it to disk and renames
/// it to `path`, then syncs the directory (best effort).
/// Without a successful `commit()` the destructor removes the temporary file and `path` is left
/// as it was (absent, or its previous content).
///
/// Opening errors (missing or unwritable directory) are not thrown by the constructor: writes
/// to the failed stream are no-ops and `commit()` reports the failure, so that a writer has a
/// single point where the whole write succeeds or throws.
///
/// Usage:
///   AtomicFileWriter out(path);
///   out.stream() << ...;
///   out.commit();  // throws InputError naming `path` if anything failed
class AtomicFileWriter {
 public:
  /// Opens `path + ".tmp-<pid>-<n>"` for binary writing (bytes are written as given, no newline
  /// translation).
  explicit AtomicFileWriter(const std::string& path);
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// The stream to write to. Valid until `commit()`.
  std::ostream& stream();

  /// Flushes, closes and fsyncs the temporary file and checks that every write succeeded,
  /// without renaming it: after it only the rename is left, so several files can be made ready
  /// before any of them replaces its target. Throws InputError naming the target path (and
  /// removes the temporary file) if the file could not be opened, written or synced. A second
  /// call does nothing; calling it after commit() is a bug (std::logic_error).
  void finish();

  /// finish() (unless done), then renames the temporary file to the target path (replacing an
  /// existing file) and syncs the directory. Throws InputError naming the target path (and
  /// removes the temporary file) if the file could not be opened, written, synced or renamed.
  /// Calling it twice is a bug (std::logic_error).
  void commit();

  /// Removes the temporary file unless `commit()` succeeded. Never throws.
  ~AtomicFileWriter();

  /// The target path given to the constructor.
  const std::string& targetPath() const { return path_; }
  /// The temporary path the data are written to before `commit()`.
  const std::string& temporaryPath() const { return temp_path_; }

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  int open_errno_ = 0;  ///< errno from opening the temporary file; 0 when it opened.
  bool finished_ = false;   ///< finish() succeeded: the temporary file is closed and synced.
  bool committed_ = false;
};

}  // namespace jawsim::fem
