#include "ehs/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "ehs/config/json_reader.hpp"
#include "ehs/io/atomic_file.hpp"

namespace ehs {

namespace {

/// "is a directory", "is a FIFO", ... for a file that is not a regular one.
std::string kind_of(mode_t m) {
  if (S_ISDIR(m)) return "is a directory";
  if (S_ISCHR(m)) return "is a character device";
  if (S_ISBLK(m)) return "is a block device";
  if (S_ISFIFO(m)) return "is a FIFO";
  if (S_ISSOCK(m)) return "is a socket";
  return "is not a regular file";
}

std::string mib(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

/// The nearest existing ancestor of `p` (p itself excluded), "." for a relative name.
std::filesystem::path existing_ancestor(const std::filesystem::path& p) {
  namespace fs = std::filesystem;
  fs::path a = p.has_parent_path() ? p.parent_path() : fs::path(".");
  struct stat st {};
  while (::lstat(a.c_str(), &st) != 0) {
    if (!a.has_parent_path() || a.parent_path() == a) return a.is_absolute() ? fs::path("/") : fs::path(".");
    a = a.parent_path();
  }
  return a;
}

/// A new file or folder may appear under `p`'s nearest existing ancestor.
void check_creatable(const std::string& path) {
  const auto a = existing_ancestor(path);
  struct stat st {};
  if (::stat(a.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw OutputError(clip(path) + ": cannot be written: " + clip(a.string()) + " is not a folder");
  if (::access(a.c_str(), W_OK | X_OK) != 0)
    throw OutputError(clip(path) + ": cannot be written: " + a.string() + ": " + std::strerror(errno));
}

}  // namespace

std::string clip(const std::string& s, std::size_t max) {
  if (s.size() <= max) return s;
  std::size_t n = max;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return s.substr(0, n) + "... (" + std::to_string(s.size()) + " bytes)";
}

std::string read_input_file(const std::string& path, const std::string& expected, std::size_t max_bytes) {
  const std::string head = clip(path) + ": cannot be read: ";
  const std::string tail = " (expected " + expected + ")";
  // O_NONBLOCK: opening a FIFO with no writer returns at once (it is refused below, unread).
  Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (f.fd < 0) throw ConfigError(head + std::strerror(errno) + tail);
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw ConfigError(head + std::strerror(errno) + tail);
  if (!S_ISREG(st.st_mode)) throw ConfigError(head + kind_of(st.st_mode) + tail);
  auto too_big = [&](std::size_t n) {
    return ConfigError(head + "is " + std::to_string(n) + " bytes, over the limit of " + mib(max_bytes) + tail);
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw too_big(static_cast<std::size_t>(st.st_size));
  const int flags = ::fcntl(f.fd, F_GETFL);
  if (flags >= 0) ::fcntl(f.fd, F_SETFL, flags & ~O_NONBLOCK);
  // Read to the end, not to st_size: /proc files say 0 and grow; at most max_bytes + 1.
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw ConfigError(head + std::strerror(errno) + tail);
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) throw too_big(text.size());
  }
  return text;
}

void check_output_file(const std::string& path, const std::string& option) {
  if (path.empty()) throw ConfigError(option + ": is empty (expected a file name)");
  if (path.back() == '/')
    throw ConfigError(option + ": " + clip(path) + ": ends in '/' (expected a file name, not a folder)");
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) throw OutputError(clip(path) + ": cannot be written: " + std::strerror(errno));
    check_creatable(path);
    return;
  }
  if (S_ISLNK(st.st_mode) && ::stat(path.c_str(), &st) != 0)
    throw ConfigError(option + ": " + clip(path) + ": is a symlink to a missing file (expected a regular file or a new file name)");
  if (S_ISDIR(st.st_mode))
    throw ConfigError(option + ": " + clip(path) + ": is a directory (expected a file name, not a folder)");
  if (!S_ISREG(st.st_mode))
    throw ConfigError(option + ": " + clip(path) + ": " + kind_of(st.st_mode) +
                      " (expected a regular file or a new file name: ehstune never replaces a device, FIFO or socket)");
  // An existing file is replaced by a rename in its folder: that folder must be writable.
  check_creatable(output_target(path));
}

void check_output_dir(const std::string& path, const std::string& option) {
  if (path.empty()) throw ConfigError(option + ": is empty (expected a folder name)");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) throw OutputError(clip(path) + ": cannot be written: " + std::strerror(errno));
    struct stat lst {};
    if (::lstat(path.c_str(), &lst) == 0)
      throw ConfigError(option + ": " + clip(path) + ": is a symlink to a missing folder (expected a folder or a new name)");
    std::string p = path;
    while (p.size() > 1 && p.back() == '/') p.pop_back();
    check_creatable(p);
    return;
  }
  if (!S_ISDIR(st.st_mode))
    throw ConfigError(option + ": " + clip(path) + ": " + (S_ISREG(st.st_mode) ? std::string("is a regular file") : kind_of(st.st_mode)) +
                      " (expected a folder or a new folder name)");
  if (::access(path.c_str(), W_OK | X_OK) != 0)
    throw OutputError(clip(path) + ": cannot be written: " + std::strerror(errno));
}

std::string output_target(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return path;
  if (S_ISLNK(st.st_mode)) {
    if (::stat(path.c_str(), &st) != 0)
      throw OutputError(clip(path) + ": is a symlink to a missing file (not replaced)");
    if (!S_ISREG(st.st_mode)) throw OutputError(clip(path) + ": is a symlink to something that " + kind_of(st.st_mode) + " (not replaced)");
    char buf[PATH_MAX];
    if (!::realpath(path.c_str(), buf)) throw OutputError(clip(path) + ": cannot be resolved: " + std::strerror(errno));
    return buf;
  }
  if (!S_ISREG(st.st_mode)) throw OutputError(clip(path) + ": " + kind_of(st.st_mode) + " (not replaced: expected a regular file)");
  return path;
}

}  // namespace ehs
