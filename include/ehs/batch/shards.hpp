#pragma once
/// \file
/// Sharding a batch, for schedulers that run independent tasks (Slurm job arrays, Kubernetes
/// Indexed Jobs), and merging the shards' outputs into one summary.

#include <cstdint>
#include <string>

#include "ehs/batch/batch_report.hpp"
#include "ehs/batch/jobs_file.hpp"

namespace ehs {

/// Shard K of N (0 <= K < N).
struct Shard {
  int index = 0, count = 1;
};
/// "K/N"; anything else is a ConfigError naming --shard.
Shard parse_shard(const std::string& text);
/// "K-of-N": a shard run writes summary.shard-K-of-N.json/.md instead of summary.json/.md.
std::string shard_name(Shard s);
/// FNV-1a (64 bit) of the job's name: the same on every machine and in every run, and a job
/// keeps its shard when other jobs are added to or removed from the file (names carry config
/// stem, method and seed, not a position; only the ".2", ".3" suffixes of duplicate jobs follow
/// file order).
std::uint64_t job_hash(const BatchJob& job);
/// job_hash(job) mod N == K.
bool in_shard(const BatchJob& job, Shard s);
/// The jobs of shard s, in file order (same file and out_dir).
Batch shard_of(const Batch& b, Shard s);
/// Builds the summary from the outputs already in out_dir (every shard's): a complete, matching
/// output is "done" (as in a single-process run), an incomplete one "interrupted", a job that a
/// shard summary or the previous summary.json records as failed (same name, config file,
/// method, seed and starts) "failed", anything else "pending" (JobOutcome::error says
/// why: "no output", "stale output (config changed)", ...). Writes summary.json and summary.md.
BatchReport merge_batch(const Batch& b);

}  // namespace ehs
