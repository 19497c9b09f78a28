#pragma once
/// \file
/// Hostile-input guards shared by every reader and writer of the CLI (README "Limits").
///
/// Inputs: a regular file of at most a stated size, opened without blocking (a FIFO with no
/// writer, a terminal or /dev/zero is refused at once, never read), read errors reported as
/// such. Outputs: a path that is a regular file, a symlink to one, or not there yet; never a
/// directory, device, FIFO or socket (or a symlink to one), checked before any work.

#include <cstddef>
#include <string>

namespace ehs {

/// Largest JSON input (config, tuned result, jobs file, sweep document), bytes.
inline constexpr std::size_t kMaxJsonBytes = std::size_t{64} << 20;
/// Largest Dakota parameters file, bytes.
inline constexpr std::size_t kMaxParamsBytes = std::size_t{16} << 20;
/// Deepest nesting of arrays and objects in a JSON input.
inline constexpr int kMaxJsonDepth = 64;
/// Largest --threads (any command); 0 means "all cores".
inline constexpr int kMaxThreads = 256;
/// Longest quote of an offending value inside a diagnostic, characters.
inline constexpr std::size_t kMaxQuote = 80;

/// The whole content of `path`, or a ConfigError "PATH: cannot be read: why (expected
/// `expected`)": not a regular file (directory, FIFO, device, socket), larger than `max_bytes`,
/// or a read error (strerror).
std::string read_input_file(const std::string& path, const std::string& expected, std::size_t max_bytes);

/// `s` cut to kMaxQuote characters (at a UTF-8 boundary) with "..." and the full length
/// appended when cut: for quoting a value of unbounded size in a one-line message.
std::string clip(const std::string& s, std::size_t max = kMaxQuote);

/// Checks, before any work, that `path` may take an output file: not empty, not ending in '/',
/// and either absent (its nearest existing ancestor a writable folder) or a regular file (or a
/// symlink to one). `option` names the option in the message ("--out"); throws ConfigError
/// (exit 2) for a path of the wrong kind and OutputError (exit 3) for a folder that cannot be
/// written. Creates nothing.
void check_output_file(const std::string& path, const std::string& option);

/// The same for an output folder (`--out-dir`, a report folder): absent (nearest existing
/// ancestor writable) or a folder (or a symlink to one). Creates nothing.
void check_output_dir(const std::string& path, const std::string& option);

/// The path a write to `path` must replace: `path` itself, or the target of a symlink to a
/// regular file. Throws OutputError when `path` (or what it points to) exists and is not a
/// regular file: the guard write_file_atomic applies at its final rename.
std::string output_target(const std::string& path);

}  // namespace ehs
