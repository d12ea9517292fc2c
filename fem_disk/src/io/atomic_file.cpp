#include "jawsim/fem_disk/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

AtomicFileWriter::AtomicFileWriter(const std::string& path)
    : path_(path), temp_path_(path + ".tmp-" + std::to_string(static_cast<long>(::getpid()))) {
  errno = 0;
  out_.open(temp_path_, std::ios::out | std::ios::binary | std::ios::trunc);
  if (!out_.is_open()) open_errno_ = errno != 0 ? errno : EIO;
}

std::ostream& AtomicFileWriter::stream() { return out_; }

void AtomicFileWriter::commit() {
  if (committed_) throw std::logic_error("AtomicFileWriter::commit() called twice for " + path_);
  const std::string fix =
      "check that the directory exists, is writable and that the disk is not full";
  if (open_errno_ != 0) {
    throw InputError(path_,
                     "cannot create the file (temporary " + temp_path_ +
                         "): " + std::strerror(open_errno_),
                     fix);
  }
  out_.flush();
  const bool write_ok = static_cast<bool>(out_);
  out_.close();
  if (!write_ok || out_.fail()) {
    std::remove(temp_path_.c_str());
    throw InputError(path_, "writing the file failed (temporary " + temp_path_ + ")", fix);
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(temp_path_.c_str());
    throw InputError(path_,
                     "cannot rename " + temp_path_ + " to the target: " +
                         std::strerror(rename_errno),
                     "check that the target is not a directory and that its directory is writable");
  }
  committed_ = true;
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  if (out_.is_open()) out_.close();
  if (open_errno_ == 0) std::remove(temp_path_.c_str());
}

}  // namespace jawsim::fem
