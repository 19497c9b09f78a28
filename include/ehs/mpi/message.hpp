#pragma once
/// \file
/// The messages MPI ranks exchange (docs/mpi.md), one struct per message, each with
/// `encode()` -> bytes and `decode(bytes)` -> message. Nothing here calls MPI: the encoding is
/// tested in the plain build (tests/mpi_message_test.cpp).
///
/// Every message starts with one byte naming its kind (MessageKind), so a message read as the
/// wrong kind, cut short or with bytes left over is refused with a MessageError instead of being
/// read as something else. Integers are 8 bytes in the machine's byte order: every rank runs the
/// same ehstune binary (mpirun/srun of one executable), as the sweep's raw Metrics records need
/// anyway.
///
/// The farm (ehs/mpi/farm.hpp):          rank r -> 0: Ready once, then Result per task;
///                                        0 -> rank r: Task, or Stop.
/// Result payloads (what a task returns): a batch job's JobResult, a sweep block's SweepBlock.
///
///     Ready      [kind]
///     Stop       [kind]
///     Task       [kind][u64 task]
///     Result     [kind][u64 task][u8 leaving: 0 or 1][payload...]
///     JobResult  [kind][u8 status][text...]        text: the tuned JSON, or the error message
///     SweepBlock [kind][u64 record size][u64 n][n Metrics records]

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ehs/sim/metrics.hpp"

namespace ehs::mpi {

/// A message that cannot be decoded: empty, cut short, of another kind, with bytes left over,
/// or with a field out of range. what() says which.
class MessageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MessageKind : std::uint8_t { ready = 1, stop = 2, task = 3, result = 4, job_result = 5, sweep_block = 6 };
/// "ready", "stop", "task", "result", "job result", "sweep block" ("unknown" otherwise).
const char* name_of(MessageKind k);
/// The kind of an encoded message (its first byte); MessageError when empty or unknown.
MessageKind kind_of(std::string_view bytes);

/// rank r -> 0, once, before its first task.
struct ReadyMessage {
  std::string encode() const;
  static ReadyMessage decode(std::string_view bytes);
};

/// 0 -> rank r: no further task; r leaves the farm.
struct StopMessage {
  std::string encode() const;
  static StopMessage decode(std::string_view bytes);
};

/// 0 -> rank r: run task `task`.
struct TaskMessage {
  std::uint64_t task = 0;
  std::string encode() const;
  static TaskMessage decode(std::string_view bytes);
};

/// rank r -> 0: task `task` is done; `payload` is what the task returned (opaque to the farm).
struct ResultMessage {
  std::uint64_t task = 0;
  /// This rank got a signal itself and stops: the whole run stops, as a single-process batch
  /// does on a signal (no further task starts anywhere).
  bool leaving = false;
  std::string payload;
  std::string encode() const;
  static ResultMessage decode(std::string_view bytes);
};

/// A batch job's outcome: the tuned-result JSON, or the error that ended the job. The error's
/// class travels with it, so rank 0 maps it to the same exit code as a single-process batch.
struct JobResultMessage {
  enum class Status : std::uint8_t {
    done = 0,          ///< text: the tuned-result document (JSON)
    config_error = 1,  ///< text: a ConfigError's message (exit code 2)
    output_error = 2,  ///< text: an OutputError's message (exit code 3)
    error = 3,         ///< text: any other error's message (exit code 1)
  };
  Status status = Status::done;
  std::string text;
  std::string encode() const;
  static JobResultMessage decode(std::string_view bytes);
};

/// A block of sweep samples: the metrics of the block's first metrics.size() samples (fewer
/// than the block holds when the rank was stopped or failed). Raw Metrics records: the same
/// binary on every rank; a record size that differs (another build) is refused.
struct SweepBlockMessage {
  std::vector<Metrics> metrics;
  std::string encode() const;
  /// Refuses more than `max_samples` records (the block's size).
  static SweepBlockMessage decode(std::string_view bytes, std::size_t max_samples);
};

}  // namespace ehs::mpi
