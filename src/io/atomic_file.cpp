#include "ehs/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "ehs/config/json_reader.hpp"
#include "ehs/io/input_file.hpp"

namespace ehs {

namespace {

/// `p` or its nearest existing ancestor.
std::filesystem::path existing_dir(std::filesystem::path p) {
  std::error_code ec;
  while (!p.empty() && !std::filesystem::exists(p, ec) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
  return p.empty() ? std::filesystem::path(".") : p;
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  if (path.empty() || path.back() == '/') throw OutputError(path + ": cannot be written: is not a file name");
  // Never a device, FIFO or socket (nor a symlink to one): a symlink to a regular file is
  // followed, so the link stays and its target is replaced.
  const std::string real = output_target(path);
  const fs::path target(real);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // The folders made here are removed again when the write fails (a full disk leaves nothing).
  std::vector<fs::path> made;
  std::error_code ec;
  for (fs::path a = dir; !a.empty() && !fs::exists(a, ec); a = a.parent_path()) {
    made.push_back(a);
    if (!a.has_parent_path() || a.parent_path() == a) break;
  }
  fs::create_directories(dir, ec);
  struct Undo {
    const std::vector<fs::path>& made;
    bool armed = true;
    ~Undo() {
      std::error_code e;
      if (armed)
        for (const auto& d : made) fs::remove(d, e);  // only if empty
    }
  } undo{made};
  std::string tmpl = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw OutputError(path + ": cannot be written: " + std::strerror(errno), errno);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmpl.c_str());
      throw OutputError(path + ": cannot be written: " + std::strerror(err), err);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    throw OutputError(path + ": cannot be written: " + std::strerror(err), err);
  }
  ::chmod(tmpl.c_str(), 0644);
  try {
    output_target(path);  // again: something may have appeared there meanwhile
  } catch (...) {
    ::unlink(tmpl.c_str());
    throw;
  }
  if (std::rename(tmpl.c_str(), real.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    throw OutputError(path + ": cannot be written: " + std::strerror(err), err);
  }
  undo.armed = false;
}

void write_dir_atomic(const std::string& out_dir, const std::string& option,
                      const std::function<void(const std::string&)>& fill) {
  namespace fs = std::filesystem;
  std::string clean = out_dir;
  while (clean.size() > 1 && clean.back() == '/') clean.pop_back();
  check_output_dir(clean, option);
  const fs::path out(clean);
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  // The folders this call creates (removed again on failure), outermost last.
  std::vector<fs::path> made;
  for (fs::path a = parent; !a.empty() && !fs::exists(a); a = a.parent_path()) {
    made.push_back(a);
    if (!a.has_parent_path() || a.parent_path() == a) break;
  }
  std::error_code ec;
  // Not created here: the writer makes it (with any missing parent) when it starts writing,
  // after its own checks, so an error or a signal before that leaves nothing at all.
  const std::string tmpl = (parent / ("." + out.filename().string() + "." + std::to_string(::getpid()) + ".tmp")).string();
  fs::remove_all(tmpl, ec);  // a leftover of a killed run with the same pid
  auto undo = [&] {
    std::error_code e2;
    fs::remove_all(tmpl, e2);
    for (const auto& d : made) fs::remove(d, e2);  // only if empty
  };
  try {
    fill(tmpl);
    if (!fs::is_directory(tmpl)) throw OutputError(clean + ": cannot be written: the writer made no folder");
    ::chmod(tmpl.c_str(), 0755);
    if (!fs::exists(out)) {
      if (std::rename(tmpl.c_str(), clean.c_str()) != 0)
        throw OutputError(clean + ": cannot be written: " + std::strerror(errno), errno);
    } else {
      // An existing folder keeps what else it holds; each new file replaces its namesake.
      for (const auto& e : fs::directory_iterator(tmpl)) {
        const fs::path to = out / e.path().filename();
        output_target(to.string());
        if (std::rename(e.path().c_str(), to.c_str()) != 0)
          throw OutputError(to.string() + ": cannot be written: " + std::strerror(errno), errno);
      }
      fs::remove(tmpl, ec);
    }
  } catch (const ConfigError&) {
    undo();
    throw;
  } catch (...) {
    // A failure on a (nearly) full file system is an output error, whatever the writer said
    // (gnuplot only says it could not write a PNG): less than 64 KiB left where it wrote.
    // Or a write of ours that failed with ENOSPC (a large PNG can fail with more than that left).
    struct statvfs vs {};
    bool full = (::statvfs(tmpl.c_str(), &vs) == 0 || ::statvfs(existing_dir(parent).c_str(), &vs) == 0) &&
                static_cast<unsigned long long>(vs.f_bavail) * vs.f_frsize < (64ull << 10);
    try {
      throw;
    } catch (const OutputError& e) {
      full = full || e.error_number() == ENOSPC;
    } catch (...) {
    }
    undo();
    if (full) throw OutputError(clean + ": cannot be written: " + std::strerror(ENOSPC) + " (nothing written)");
    throw;
  }
}

}  // namespace ehs
