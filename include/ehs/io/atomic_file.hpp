#pragma once
/// \file
/// Atomic output: write to a temporary file in the same folder, flush, then rename over the
/// target, so a reader never sees a half-written file and a failed write leaves the old one.

#include <functional>
#include <stdexcept>
#include <string>

namespace ehs {

/// An output that cannot be written (exit 3). `error_number()` is the errno of the system call
/// that failed (ENOSPC: the disk is full), 0 when there was none.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what, int error_number = 0)
      : std::runtime_error(what), error_number_(error_number) {}
  int error_number() const { return error_number_; }

 private:
  int error_number_;
};

/// Writes `content` to `path` atomically; throws OutputError with a one-line message.
/// A symlink to a regular file is followed; a device, FIFO, socket or folder (or a symlink to
/// one) is never replaced (OutputError).
void write_file_atomic(const std::string& path, const std::string& content);

/// Writes a whole folder atomically: `fill` writes into a fresh temporary folder beside
/// `out_dir`, which then becomes `out_dir` (or, when `out_dir` exists, each of its files is
/// moved in). On any exception nothing is left behind (the temporary folder and any parent
/// this call created are removed); a failure on a full file system becomes an OutputError.
/// `option` names the folder in messages ("--out", "--report").
void write_dir_atomic(const std::string& out_dir, const std::string& option,
                      const std::function<void(const std::string&)>& fill);

}  // namespace ehs
