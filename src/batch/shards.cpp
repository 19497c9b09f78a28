#include "ehs/batch/shards.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "ehs/batch/batch_summary.hpp"
#include "ehs/batch/resume.hpp"
#include "ehs/batch/scheduler.hpp"
#include "ehs/config/json_reader.hpp"
#include "ehs/core/hash.hpp"
#include "ehs/tune/summary.hpp"

namespace ehs {

namespace fs = std::filesystem;

Shard parse_shard(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return ConfigError("--shard: is \"" + text + "\"" + why + " (expected K/N with 0 <= K < N, e.g. 0/4)");
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) throw bad("");
  const auto number = [&](const std::string& part) -> long long {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos) throw bad("");
    return std::stoll(part);
  };
  const long long k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (n < 1) throw bad(", N < 1");
  if (k >= n) throw bad(", K >= N");
  return Shard{static_cast<int>(k), static_cast<int>(n)};
}

std::string shard_name(Shard s) { return std::to_string(s.index) + "-of-" + std::to_string(s.count); }

std::uint64_t job_hash(const BatchJob& job) {
  return fnv1a64(job.name);
}

bool in_shard(const BatchJob& job, Shard s) { return job_hash(job) % static_cast<std::uint64_t>(s.count) == static_cast<std::uint64_t>(s.index); }

Batch shard_of(const Batch& b, Shard s) {
  Batch out;
  out.file = b.file;
  out.out_dir = b.out_dir;
  for (const auto& j : b.jobs)
    if (in_shard(j, s)) out.jobs.push_back(j);
  return out;
}

BatchReport merge_batch(const Batch& b) {
  check_out_dir(b.out_dir);
  BatchReport rep;
  rep.jobs.resize(b.jobs.size());
  // Errors that earlier runs recorded in their summaries (a failed job writes no output): the
  // shards' and a previous summary.json (a plain or MPI run), read before it is rewritten. An
  // entry counts only for the same job: name, config file, method, seed and starts.
  std::map<std::string, BatchSummaryEntry> recorded_errors;
  std::error_code ec;
  if (fs::is_directory(b.out_dir, ec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(b.out_dir, ec)) {
      const std::string n = e.path().filename().string();
      if ((n == "summary.json" || n.rfind("summary.shard-", 0) == 0) && e.path().extension() == ".json")
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      nlohmann::json list;
      try {
        list = read_json_file(f.string());
      } catch (const std::exception&) {
        continue;  // a damaged summary only loses its error messages
      }
      if (!list.is_array()) continue;
      for (std::size_t k = 0; k < list.size(); ++k) {
        try {
          BatchSummaryEntry e = batch_summary_entry_from_json(list[k], f.string(), "/" + std::to_string(k));
          if (e.status == JobStatus::failed) recorded_errors[e.job] = std::move(e);
        } catch (const std::exception&) {
          // a damaged entry only loses its error message
        }
      }
    }
  }
  auto recorded_error = [&](const BatchJob& job) -> std::string {
    const auto it = recorded_errors.find(job.name);
    if (it == recorded_errors.end()) return "";
    const BatchSummaryEntry& e = it->second;
    if (e.config != job.config_file || e.method != job.method || e.seed != job.seed || e.starts != job.starts) return "";
    return e.error.value_or("");
  };
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const BatchJob& job = b.jobs[i];
    JobOutcome& out = rep.jobs[i];
    out.file = (fs::path(b.out_dir) / (job.name + ".json")).string();
    if (fs::exists(out.file, ec)) {
      try {
        nlohmann::json doc = load_result(out.file);
        const std::string reason = stale_reason(job, doc);
        if (reason.empty()) {
          out.status = JobStatus::done;  // as the single-process batch that ran it reports it
          out.result = tune_result_from_json(doc, out.file);
          continue;
        }
        if (reason == "incomplete") {
          out.status = JobStatus::interrupted;
          out.result = tune_result_from_json(doc, out.file);
          continue;
        }
        out.error = "stale output (" + reason + ")";
      } catch (const std::exception&) {
        out.error = "not a tuned result";
      }
    }
    if (const std::string err = recorded_error(job); !err.empty()) {
      out.status = JobStatus::failed;
      out.error = err;
    } else if (out.error.empty()) {
      out.error = "no output";  // pending: why (summary_json shows errors of failed jobs only)
    }
  }
  write_summary(b, rep, "summary");
  return rep;
}


}  // namespace ehs
