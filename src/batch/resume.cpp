#include "ehs/batch/resume.hpp"

#include <filesystem>

#include "ehs/tune/summary.hpp"

namespace ehs {

namespace fs = std::filesystem;

namespace {

nlohmann::json stop_json(const StopCriteria& s) {
  return {{"max_evals", s.max_evals}, {"xtol_rel", s.xtol_rel}, {"ftol_rel", s.ftol_rel}, {"max_time_s", s.max_time_s}};
}

}  // namespace

std::string stale_reason(const BatchJob& job, const nlohmann::json& result) {
  try {
    if (!result.is_object()) return "not a tuned result";
    if (!result.contains("complete") || !result["complete"].is_boolean() || !result["complete"].get<bool>())
      return "incomplete";
    if (!result.contains("config_hash") || result["config_hash"] != job.config_hash) return "config changed";
    if (!result.contains("method") || result["method"] != job.method) return "method changed";
    if (!result.contains("seed") || result["seed"] != job.seed) return "seed changed";
    if (!result.contains("starts") || result["starts"] != job.starts) return "starts changed";
    if (!result.contains("stop_criteria") || result["stop_criteria"] != stop_json(job.stop))
      return "stop criteria changed";
    return "";
  } catch (const std::exception&) {
    return "not a tuned result";
  }
}

std::vector<std::size_t> scan_outputs(const Batch& b, bool force, BatchReport& rep,
                                      const std::function<void(const std::string&)>& log) {
  rep.jobs.resize(b.jobs.size());
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const BatchJob& job = b.jobs[i];
    JobOutcome& out = rep.jobs[i];
    out.file = (fs::path(b.out_dir) / (job.name + ".json")).string();
    std::error_code ec;
    if (!force && fs::exists(out.file, ec)) {
      std::string reason;
      std::optional<TuneResult> result;
      try {
        const nlohmann::json doc = load_result(out.file);
        reason = stale_reason(job, doc);
        if (reason.empty()) result = tune_result_from_json(doc, out.file);
      } catch (const std::exception&) {
        reason = "not a tuned result";
      }
      if (reason.empty()) {
        out.status = JobStatus::skipped;
        out.result = std::move(result);
        if (log) log("skip " + job.name + ": up to date (" + out.file + ")");
        continue;
      }
      if (log) log("redo " + job.name + ": " + reason);
    }
    todo.push_back(i);
  }
  return todo;
}


}  // namespace ehs
