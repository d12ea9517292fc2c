#include "jawsim/fem_disk/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {

// A process-wide sequence number, so that two writers of one path in one process (two threads,
// or nested writers) get different temporary files.
std::atomic<unsigned long long> temp_sequence{0};

std::string temporaryPathFor(const std::string& path) {
  return path + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
         std::to_string(temp_sequence.fetch_add(1, std::memory_order_relaxed));
}

// Forces the file's data to disk; the errno of the failure, 0 on success.
int syncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno != 0 ? errno : EIO;
  int result = 0;
  if (::fsync(fd) != 0) result = errno != 0 ? errno : EIO;
  ::close(fd);
  return result;
}

// Makes the rename durable. Best effort: some file systems refuse to sync a directory, and the
// file itself is complete by then.
void syncDirectoryOf(const std::string& path) {
  std::string directory = std::filesystem::path(path).parent_path().string();
  if (directory.empty()) directory = ".";
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(const std::string& path)
    : path_(path), temp_path_(temporaryPathFor(path)) {
  errno = 0;
  out_.open(temp_path_, std::ios::out | std::ios::binary | std::ios::trunc);
  if (!out_.is_open()) open_errno_ = errno != 0 ? errno : EIO;
}

std::ostream& AtomicFileWriter::stream() { return out_; }

void AtomicFileWriter::finish() {
  if (committed_) throw std::logic_error("AtomicFileWriter::finish() after commit() for " + path_);
  if (finished_) return;
  const std::string fix =
      "check that the directory exists, is writable and that the disk is not full";
  if (open_errno_ != 0) {
    throw InputError(
        path_,
        "cannot create the file (temporary " + temp_path_ + "): " + std::strerror(open_errno_),
        fix);
  }
  out_.flush();
  const bool write_ok = static_cast<bool>(out_);
  out_.close();
  if (!write_ok || out_.fail()) {
    std::remove(temp_path_.c_str());
    throw InputError(path_, "writing the file failed (temporary " + temp_path_ + ")", fix);
  }
  // Without this a crash soon after the rename can leave an empty target on some file systems
  // (the rename reaches the disk before the data).
  const int sync_errno = syncFile(temp_path_);
  if (sync_errno != 0) {
    std::remove(temp_path_.c_str());
    throw InputError(path_,
                     "cannot sync the file to disk (temporary " + temp_path_ +
                         "): " + std::strerror(sync_errno),
                     fix);
  }
  finished_ = true;
}

void AtomicFileWriter::commit() {
  if (committed_) throw std::logic_error("AtomicFileWriter::commit() called twice for " + path_);
  finish();
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(temp_path_.c_str());
    throw InputError(
        path_, "cannot rename " + temp_path_ + " to the target: " + std::strerror(rename_errno),
        "check that the target is not a directory and that its directory is writable");
  }
  committed_ = true;
  syncDirectoryOf(path_);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  if (out_.is_open()) out_.close();
  if (open_errno_ == 0) std::remove(temp_path_.c_str());
}

}  // namespace jawsim::fem
