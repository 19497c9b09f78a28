#include "ehs/batch/batch_summary.hpp"

#include <filesystem>

#include "batch_text.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/tune/summary.hpp"

namespace ehs {

namespace fs = std::filesystem;
using namespace batch_text;


void write_summary(const Batch& b, BatchReport& rep, const std::string& stem) {
  rep.summary_json = (fs::path(b.out_dir) / (stem + ".json")).string();
  rep.summary_md = (fs::path(b.out_dir) / (stem + ".md")).string();
  write_file_atomic(rep.summary_json, summary_json(b, rep).dump(2) + "\n");
  write_file_atomic(rep.summary_md, summary_markdown(b, rep));
}

nlohmann::json summary_json(const Batch& b, const BatchReport& r) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const BatchJob& job = b.jobs[i];
    const JobOutcome& out = i < r.jobs.size() ? r.jobs[i] : JobOutcome{};
    const nlohmann::json& res = out.result;
    nlohmann::json e;
    e["job"] = job.name;
    e["config"] = job.config_file;
    e["method"] = job.method;
    e["seed"] = job.seed;
    e["starts"] = job.starts;
    e["status"] = name_of(out.status);
    const nlohmann::json* complete = at(res, "/complete");
    e["complete"] = complete && complete->is_boolean() && complete->get<bool>();
    e["objective"] = number_at(res, "/tuned/objective");
    e["mse"] = number_at(res, "/tuned/metrics/mse");
    e["chattering"] = number_at(res, "/tuned/metrics/chattering");
    e["validation_objective"] = number_at(res, "/validation/tuned/objective");
    e["validation_mse"] = number_at(res, "/validation/tuned/metrics/mse");
    e["evaluations"] = number_at(res, "/evaluations");
    e["wall_time_s"] = number_at(res, "/wall_time_s");
    e["file"] = res.is_object() ? nlohmann::json(relative_to(out.file, b.out_dir)) : nlohmann::json(nullptr);
    if (out.status == JobStatus::failed) e["error"] = out.error;
    list.push_back(e);
  }
  return list;
}

std::string summary_markdown(const Batch& b, const BatchReport& r) {
  std::string s = "# Batch " + (b.file.empty() ? b.out_dir : b.file) + "\n\n";
  s += std::to_string(b.jobs.size()) + " jobs: " + std::to_string(r.count(JobStatus::done)) + " done, " +
       std::to_string(r.count(JobStatus::skipped)) + " skipped (up to date), " +
       std::to_string(r.count(JobStatus::interrupted)) + " interrupted, " + std::to_string(r.count(JobStatus::pending)) +
       " not run, " + std::to_string(r.count(JobStatus::failed)) + " failed.\n\n";
  const nlohmann::json list = summary_json(b, r);
  std::vector<ResultRow> rows;
  std::vector<std::vector<std::string>> cells;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& e = list[i];
    std::string status = e["status"].get<std::string>();
    if (e.contains("error")) status += ": " + e["error"].get<std::string>();
    cells.push_back({e["job"].get<std::string>(), e["config"].get<std::string>(), e["method"].get<std::string>(),
                     e["seed"].dump(), e["starts"].dump(), status, cell(e["mse"]), cell(e["validation_mse"]),
                     cell(e["objective"]), cell(e["evaluations"]), cell(e["wall_time_s"], 3), cell(e["file"])});
    if (i < r.jobs.size() && r.jobs[i].result.is_object()) rows.push_back({b.jobs[i].name, r.jobs[i].result});
  }
  s += markdown_table({"job", "config", "method", "seed", "starts", "status", "MSE train (m²)", "MSE validation (m²)",
                       "objective", "evaluations", "wall time (s)", "file"},
                      cells);
  if (!rows.empty()) s += "\n## Results\n\n" + results_table(rows);
  return s;
}


}  // namespace ehs
