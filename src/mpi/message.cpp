#include "ehs/mpi/message.hpp"

#include <cstddef>
#include <cstring>
#include <type_traits>

namespace ehs::mpi {

namespace {

static_assert(std::is_trivially_copyable_v<Metrics> && std::is_standard_layout_v<Metrics>,
              "sweep blocks travel as raw Metrics records");

void put_u64(std::string& buf, std::uint64_t v) {
  char b[8];
  std::memcpy(b, &v, 8);
  buf.append(b, 8);
}

/// Reads a message field by field; every read checks that the bytes are there.
class Reader {
 public:
  Reader(std::string_view bytes, MessageKind want) : bytes_(bytes), want_(want) {
    const MessageKind k = kind_of(bytes);
    if (k != want) fail(std::string("is a ") + name_of(k) + " message");
    pos_ = 1;
  }
  std::uint64_t u64(const char* field) {
    need(8, field);
    std::uint64_t v;
    std::memcpy(&v, bytes_.data() + pos_, 8);
    pos_ += 8;
    return v;
  }
  std::uint8_t u8(const char* field) {
    need(1, field);
    return static_cast<std::uint8_t>(bytes_[pos_++]);
  }
  std::string_view bytes(std::size_t n, const char* field) {
    need(n, field);
    const std::string_view v = bytes_.substr(pos_, n);
    pos_ += n;
    return v;
  }
  std::string_view rest() {
    const std::string_view v = bytes_.substr(pos_);
    pos_ = bytes_.size();
    return v;
  }
  std::size_t left() const { return bytes_.size() - pos_; }
  void finish() const {
    if (pos_ != bytes_.size()) fail("has " + std::to_string(bytes_.size() - pos_) + " bytes after its last field");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw MessageError(std::string("MPI message: ") + what + " (expected a " + name_of(want_) + " message)");
  }

 private:
  void need(std::size_t n, const char* field) const {
    if (bytes_.size() - pos_ < n)
      fail("is cut short at " + std::string(field) + " (" + std::to_string(bytes_.size()) + " bytes)");
  }
  std::string_view bytes_;
  MessageKind want_;
  std::size_t pos_ = 0;
};

std::string start(MessageKind k) { return std::string(1, static_cast<char>(k)); }

}  // namespace

const char* name_of(MessageKind k) {
  switch (k) {
    case MessageKind::ready: return "ready";
    case MessageKind::stop: return "stop";
    case MessageKind::task: return "task";
    case MessageKind::result: return "result";
    case MessageKind::job_result: return "job result";
    case MessageKind::sweep_block: return "sweep block";
  }
  return "unknown";
}

MessageKind kind_of(std::string_view bytes) {
  if (bytes.empty()) throw MessageError("MPI message: is empty (expected a kind byte first)");
  const auto k = static_cast<std::uint8_t>(bytes[0]);
  if (k < static_cast<std::uint8_t>(MessageKind::ready) || k > static_cast<std::uint8_t>(MessageKind::sweep_block))
    throw MessageError("MPI message: starts with " + std::to_string(k) + ", not a message kind (expected 1 to 6)");
  return static_cast<MessageKind>(k);
}

std::string ReadyMessage::encode() const { return start(MessageKind::ready); }

ReadyMessage ReadyMessage::decode(std::string_view bytes) {
  Reader(bytes, MessageKind::ready).finish();
  return {};
}

std::string StopMessage::encode() const { return start(MessageKind::stop); }

StopMessage StopMessage::decode(std::string_view bytes) {
  Reader(bytes, MessageKind::stop).finish();
  return {};
}

std::string TaskMessage::encode() const {
  std::string b = start(MessageKind::task);
  put_u64(b, task);
  return b;
}

TaskMessage TaskMessage::decode(std::string_view bytes) {
  Reader r(bytes, MessageKind::task);
  TaskMessage m;
  m.task = r.u64("the task");
  r.finish();
  return m;
}

std::string ResultMessage::encode() const {
  std::string b = start(MessageKind::result);
  b.reserve(10 + payload.size());
  put_u64(b, task);
  b.push_back(leaving ? 1 : 0);
  b += payload;
  return b;
}

ResultMessage ResultMessage::decode(std::string_view bytes) {
  Reader r(bytes, MessageKind::result);
  ResultMessage m;
  m.task = r.u64("the task");
  const std::uint8_t leaving = r.u8("the leaving flag");
  if (leaving > 1) r.fail("has a leaving flag of " + std::to_string(leaving) + " (0 or 1)");
  m.leaving = leaving != 0;
  m.payload = std::string(r.rest());
  return m;
}

std::string JobResultMessage::encode() const {
  std::string b = start(MessageKind::job_result);
  b.push_back(static_cast<char>(status));
  b += text;
  return b;
}

JobResultMessage JobResultMessage::decode(std::string_view bytes) {
  Reader r(bytes, MessageKind::job_result);
  JobResultMessage m;
  const std::uint8_t s = r.u8("the status");
  if (s > static_cast<std::uint8_t>(Status::error)) r.fail("has a status of " + std::to_string(s) + " (0 to 3)");
  m.status = static_cast<Status>(s);
  m.text = std::string(r.rest());
  return m;
}

std::string SweepBlockMessage::encode() const {
  std::string b = start(MessageKind::sweep_block);
  b.reserve(17 + metrics.size() * sizeof(Metrics));
  put_u64(b, sizeof(Metrics));
  put_u64(b, metrics.size());
  if (!metrics.empty()) b.append(reinterpret_cast<const char*>(metrics.data()), metrics.size() * sizeof(Metrics));
  return b;
}

SweepBlockMessage SweepBlockMessage::decode(std::string_view bytes, std::size_t max_samples) {
  Reader r(bytes, MessageKind::sweep_block);
  const std::uint64_t size = r.u64("the record size");
  if (size != sizeof(Metrics))
    r.fail("holds records of " + std::to_string(size) + " bytes, this build's are " + std::to_string(sizeof(Metrics)) +
           " (every rank must run the same ehstune)");
  const std::uint64_t n = r.u64("the sample count");
  if (n > max_samples) r.fail("holds " + std::to_string(n) + " samples, over the block's " + std::to_string(max_samples));
  if (r.left() % sizeof(Metrics) != 0 || r.left() / sizeof(Metrics) != n)
    r.fail("has " + std::to_string(r.left()) + " bytes of records for " + std::to_string(n) + " samples of " +
           std::to_string(sizeof(Metrics)) + " bytes");
  const std::string_view raw = r.bytes(n * sizeof(Metrics), "the records");
  SweepBlockMessage m;
  m.metrics.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const char* rec = raw.data() + i * sizeof(Metrics);
    // A bool holding anything but 0 or 1 is undefined behaviour once read: refuse it here.
    const auto flag = static_cast<unsigned char>(rec[offsetof(Metrics, diverged)]);
    if (flag > 1) r.fail("has sample " + std::to_string(i) + " with a diverged flag of " + std::to_string(flag) + " (0 or 1)");
    std::memcpy(static_cast<void*>(&m.metrics[i]), rec, sizeof(Metrics));
  }
  r.finish();
  return m;
}

}  // namespace ehs::mpi
