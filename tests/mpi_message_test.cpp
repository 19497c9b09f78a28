// The messages MPI ranks exchange (ehs/mpi/message.hpp), without MPI: every kind survives a
// round trip, and truncated, oversized, mistyped or garbage bytes are refused with a
// MessageError instead of being read as something else.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ehs/mpi/message.hpp"

namespace {

using namespace ehs::mpi;

ehs::Metrics sample_metrics(int i) {
  ehs::Metrics m;
  m.mse = 1e-3 * (i + 1);
  m.rmse = 0.5 + i;
  m.std_x = 2.5e-2;
  m.max_abs_e = 1.0 / 3.0;
  m.iae = std::numeric_limits<double>::denorm_min();
  m.effort = 1e300;
  m.chattering = -0.0;
  m.max_abs_u = 10;
  m.samples = 62830 + static_cast<std::size_t>(i);
  m.diverged = i % 2 == 1;
  m.diverged_at_s = m.diverged ? 12.5 : 0;
  return m;
}

void expect_same_metrics(const ehs::Metrics& a, const ehs::Metrics& b) {
  for (auto [x, y] : {std::pair{a.mse, b.mse}, {a.rmse, b.rmse}, {a.std_x, b.std_x}, {a.max_abs_e, b.max_abs_e},
                      {a.iae, b.iae}, {a.effort, b.effort}, {a.chattering, b.chattering}, {a.max_abs_u, b.max_abs_u},
                      {a.diverged_at_s, b.diverged_at_s}})
    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << x << " vs " << y;  // bit for bit (-0.0 too)
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.diverged, b.diverged);
}

/// Every prefix of `bytes` shorter than `min_size` is refused by `decode`.
template <class F>
void expect_prefixes_refused(const std::string& bytes, std::size_t min_size, F decode) {
  for (std::size_t n = 0; n < min_size && n <= bytes.size(); ++n)
    EXPECT_THROW(decode(std::string_view(bytes).substr(0, n)), MessageError) << n << " bytes";
}

TEST(MpiMessage, ReadyAndStopRoundTrip) {
  const std::string r = ReadyMessage{}.encode(), s = StopMessage{}.encode();
  EXPECT_EQ(kind_of(r), MessageKind::ready);
  EXPECT_EQ(kind_of(s), MessageKind::stop);
  EXPECT_NO_THROW(ReadyMessage::decode(r));
  EXPECT_NO_THROW(StopMessage::decode(s));
  EXPECT_THROW(ReadyMessage::decode(s), MessageError);  // the other kind
  EXPECT_THROW(StopMessage::decode(r), MessageError);
  EXPECT_THROW(ReadyMessage::decode(r + "x"), MessageError);  // bytes left over
  EXPECT_THROW(StopMessage::decode(""), MessageError);
}

TEST(MpiMessage, TaskRoundTrip) {
  for (const std::uint64_t t : {std::uint64_t{0}, std::uint64_t{7}, std::numeric_limits<std::uint64_t>::max()}) {
    const std::string b = TaskMessage{t}.encode();
    EXPECT_EQ(b.size(), 9u);
    EXPECT_EQ(TaskMessage::decode(b).task, t);
    expect_prefixes_refused(b, b.size(), TaskMessage::decode);
    EXPECT_THROW(TaskMessage::decode(b + '\0'), MessageError);
  }
}

TEST(MpiMessage, ResultRoundTrip) {
  std::string payload = "{\"tuned\": 1}";
  payload.push_back('\0');  // payloads are bytes, not C strings
  payload += "\xff tail";
  for (const bool leaving : {false, true}) {
    const ResultMessage m{42, leaving, payload};
    const std::string b = m.encode();
    const ResultMessage d = ResultMessage::decode(b);
    EXPECT_EQ(d.task, 42u);
    EXPECT_EQ(d.leaving, leaving);
    EXPECT_EQ(d.payload, payload);
    expect_prefixes_refused(b, 10, ResultMessage::decode);
  }
  const ResultMessage empty = ResultMessage::decode(ResultMessage{3, false, ""}.encode());
  EXPECT_EQ(empty.task, 3u);
  EXPECT_EQ(empty.payload, "");
  std::string bad_flag = ResultMessage{1, true, "p"}.encode();
  bad_flag[9] = 2;
  EXPECT_THROW(ResultMessage::decode(bad_flag), MessageError);
}

TEST(MpiMessage, JobResultRoundTripsEveryStatus) {
  using S = JobResultMessage::Status;
  for (const S s : {S::done, S::config_error, S::output_error, S::error}) {
    const JobResultMessage m{s, s == S::done ? "{\"complete\": true}" : "cfg.json: /tuning: is 3 (expected ...)"};
    const JobResultMessage d = JobResultMessage::decode(m.encode());
    EXPECT_EQ(d.status, s);
    EXPECT_EQ(d.text, m.text);
  }
  EXPECT_EQ(JobResultMessage::decode(JobResultMessage{S::error, ""}.encode()).text, "");
  std::string bad = JobResultMessage{S::done, "x"}.encode();
  bad[1] = 4;  // no such status
  EXPECT_THROW(JobResultMessage::decode(bad), MessageError);
  expect_prefixes_refused(JobResultMessage{S::done, "x"}.encode(), 2, JobResultMessage::decode);
}

TEST(MpiMessage, SweepBlockRoundTripsBitForBit) {
  for (const int n : {0, 1, 8}) {
    SweepBlockMessage m;
    for (int i = 0; i < n; ++i) m.metrics.push_back(sample_metrics(i));
    const std::string b = m.encode();
    EXPECT_EQ(b.size(), 17 + n * sizeof(ehs::Metrics));
    const SweepBlockMessage d = SweepBlockMessage::decode(b, 8);
    ASSERT_EQ(d.metrics.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) expect_same_metrics(d.metrics[i], m.metrics[i]);
  }
}

TEST(MpiMessage, SweepBlockRefusesMalformedBlocks) {
  SweepBlockMessage m;
  for (int i = 0; i < 3; ++i) m.metrics.push_back(sample_metrics(i));
  const std::string b = m.encode();
  auto decode8 = [](std::string_view v) { return SweepBlockMessage::decode(v, 8); };
  expect_prefixes_refused(b, b.size(), decode8);                           // every truncation
  EXPECT_THROW(SweepBlockMessage::decode(b + "x", 8), MessageError);       // a byte too many
  EXPECT_THROW(SweepBlockMessage::decode(b, 2), MessageError);             // more than the block holds
  std::string other_build = b;
  other_build[1] = static_cast<char>(other_build[1] + 8);                   // another record size
  EXPECT_THROW(SweepBlockMessage::decode(other_build, 8), MessageError);
  std::string huge = b;
  std::memset(huge.data() + 9, 0xff, 8);                                    // a count of 2^64 - 1
  EXPECT_THROW(SweepBlockMessage::decode(huge, std::numeric_limits<std::size_t>::max()), MessageError);
  std::string bad_bool = b;
  bad_bool[17 + offsetof(ehs::Metrics, diverged)] = 7;                      // not a bool
  EXPECT_THROW(SweepBlockMessage::decode(bad_bool, 8), MessageError);
}

TEST(MpiMessage, EveryDecoderRefusesGarbageAndOtherKinds) {
  const std::vector<std::pair<MessageKind, std::function<void(std::string_view)>>> decoders{
      {MessageKind::ready, [](std::string_view b) { ReadyMessage::decode(b); }},
      {MessageKind::stop, [](std::string_view b) { StopMessage::decode(b); }},
      {MessageKind::task, [](std::string_view b) { TaskMessage::decode(b); }},
      {MessageKind::result, [](std::string_view b) { ResultMessage::decode(b); }},
      {MessageKind::job_result, [](std::string_view b) { JobResultMessage::decode(b); }},
      {MessageKind::sweep_block, [](std::string_view b) { SweepBlockMessage::decode(b, 8); }},
  };
  const std::vector<std::string> garbage{"", std::string(1, '\0'), "\x07", "\xff\xff\xff", "D{\"tuned\": {}}", "Cconfig error"};
  for (const auto& g : garbage)
    for (const auto& [kind, decode] : decoders) EXPECT_THROW(decode(g), MessageError) << name_of(kind) << ": " << g;
  // Each kind is refused by every other kind's decoder.
  const std::vector<std::string> all{ReadyMessage{}.encode(), StopMessage{}.encode(), TaskMessage{1}.encode(),
                                     ResultMessage{1, false, "p"}.encode(),
                                     JobResultMessage{JobResultMessage::Status::done, "{}"}.encode(),
                                     SweepBlockMessage{}.encode()};
  for (const auto& bytes : all)
    for (const auto& [kind, decode] : decoders) {
      if (kind == kind_of(bytes)) {
        EXPECT_NO_THROW(decode(bytes)) << name_of(kind);
      } else {
        EXPECT_THROW(decode(bytes), MessageError) << name_of(kind) << " decoding a " << name_of(kind_of(bytes));
      }
    }
  try {
    TaskMessage::decode(StopMessage{}.encode());
    ADD_FAILURE() << "no error";
  } catch (const MessageError& e) {
    EXPECT_STREQ(e.what(), "MPI message: is a stop message (expected a task message)");
  }
}

}  // namespace
