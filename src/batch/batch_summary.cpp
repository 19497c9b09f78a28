#include "ehs/batch/batch_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "batch_text.hpp"
#include "ehs/config/json_reader.hpp"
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

namespace {

constexpr const char* kExpected = " (expected the summary.json that `ehstune batch` writes)";

/// A required member, whatever its value (null included): missing is an error.
const nlohmann::json& member(JsonReader& r, const char* k, const char* expected) {
  if (!r.has(k)) r.fail_missing(k, std::string(expected) + ", as `ehstune batch` writes it");
  return r.raw(k);
}

std::string req_string(JsonReader& r, const char* k) {
  const nlohmann::json& v = member(r, k, "a string");
  if (!v.is_string()) r.fail(k, "is " + json_type_name(v) + " (expected a string)");
  return v.get<std::string>();
}

// The figures (complete ... file) may be missing, read as false or null: they restate the
// results, and an entry written by hand (a test, a script) names only the job and its status.
std::optional<std::string> string_or_null(JsonReader& r, const char* k) {
  if (!r.has(k)) return std::nullopt;
  const nlohmann::json& v = r.raw(k);
  if (v.is_null()) return std::nullopt;
  if (!v.is_string()) r.fail(k, "is " + json_type_name(v) + " (expected a string or null)");
  return v.get<std::string>();
}

std::optional<double> number_or_null(JsonReader& r, const char* k) {
  if (!r.has(k)) return std::nullopt;
  const nlohmann::json& v = r.raw(k);
  if (v.is_null()) return std::nullopt;
  if (!v.is_number()) r.fail(k, "is " + json_type_name(v) + " (expected a number or null)");
  return v.get<double>();
}

}  // namespace

std::size_t BatchSummary::count(JobStatus s) const {
  return static_cast<std::size_t>(
      std::count_if(jobs.begin(), jobs.end(), [&](const BatchSummaryEntry& e) { return e.status == s; }));
}

std::string BatchSummary::brief_report() const {
  std::string s = "batch: " + std::to_string(jobs.size()) + " jobs: " + std::to_string(count(JobStatus::done)) +
                  " done, " + std::to_string(count(JobStatus::skipped)) + " skipped, " +
                  std::to_string(count(JobStatus::interrupted)) + " interrupted, " +
                  std::to_string(count(JobStatus::pending)) + " not run, " + std::to_string(count(JobStatus::failed)) +
                  " failed\n";
  const BatchSummaryEntry* best = nullptr;
  long evals = 0;
  double wall = 0;
  for (const auto& e : jobs) {
    if (e.mse && std::isfinite(*e.mse) && (!best || *e.mse < *best->mse)) best = &e;
    evals += e.evaluations.value_or(0);
    wall += e.wall_time_s.value_or(0);
  }
  s += best ? "best MSE " + g(*best->mse) + " m² (" + best->job + ", " + best->method + ")\n"
            : std::string("best MSE: none (no job has a result)\n");
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", wall);
  s += std::to_string(evals) + " evaluations, " + t + " s of tuning\n";
  return s;
}

BatchSummary batch_summary(const Batch& b, const BatchReport& r) {
  BatchSummary s;
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const BatchJob& job = b.jobs[i];
    const JobOutcome& out = i < r.jobs.size() ? r.jobs[i] : JobOutcome{};
    const std::optional<TuneResult>& res = out.result;
    BatchSummaryEntry e;
    e.job = job.name;
    e.config = job.config_file;
    e.method = job.method;
    e.seed = job.seed;
    e.starts = job.starts;
    e.status = out.status;
    if (res) {
      e.complete = res->complete;
      e.objective = finite_or_none(res->tuned.objective);
      e.mse = finite_or_none(res->tuned.metrics.mse);
      e.chattering = finite_or_none(res->tuned.metrics.chattering);
      if (res->validation) {
        e.validation_objective = finite_or_none(res->validation->tuned.objective);
        e.validation_mse = finite_or_none(res->validation->tuned.metrics.mse);
      }
      e.evaluations = res->evaluations;
      e.wall_time_s = finite_or_none(res->wall_time_s);
      e.file = relative_to(out.file, b.out_dir);
    }
    if (out.status == JobStatus::failed) e.error = out.error;
    s.jobs.push_back(std::move(e));
  }
  return s;
}

nlohmann::json to_json(const BatchSummaryEntry& e) {
  nlohmann::json j;
  j["job"] = e.job;
  j["config"] = e.config;
  j["method"] = e.method;
  j["seed"] = e.seed;
  j["starts"] = e.starts;
  j["status"] = name_of(e.status);
  j["complete"] = e.complete;
  j["objective"] = or_null(e.objective);
  j["mse"] = or_null(e.mse);
  j["chattering"] = or_null(e.chattering);
  j["validation_objective"] = or_null(e.validation_objective);
  j["validation_mse"] = or_null(e.validation_mse);
  j["evaluations"] = or_null(e.evaluations);
  j["wall_time_s"] = or_null(e.wall_time_s);
  j["file"] = or_null(e.file);
  if (e.error) j["error"] = *e.error;
  return j;
}

nlohmann::json to_json(const BatchSummary& s) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : s.jobs) list.push_back(to_json(e));
  return list;
}

BatchSummaryEntry batch_summary_entry_from_json(const nlohmann::json& j, const std::string& file,
                                                const std::string& path) {
  if (!j.is_object())
    throw ConfigError(file + ": " + path + ": is " + json_type_name(j) + kExpected);
  JsonReader r(j, file, path);
  BatchSummaryEntry e;
  e.job = req_string(r, "job");
  e.config = req_string(r, "config");
  e.method = req_string(r, "method");
  member(r, "seed", "an unsigned integer");
  e.seed = r.unsigned_integer("seed", 0);
  const nlohmann::json& starts = member(r, "starts", "an integer >= 1");
  if (!starts.is_number_integer() || starts.get<long long>() < 1 || starts.get<long long>() > 1000000)
    r.fail("starts", "is " + (starts.is_number() ? starts.dump() : json_type_name(starts)) + " (expected an integer >= 1)");
  e.starts = starts.get<int>();
  std::vector<std::string> names;
  for (JobStatus st : {JobStatus::pending, JobStatus::skipped, JobStatus::done, JobStatus::interrupted, JobStatus::failed})
    names.push_back(name_of(st));
  member(r, "status", "a job status");
  const std::string status = r.choice("status", "", names);
  for (JobStatus st : {JobStatus::pending, JobStatus::skipped, JobStatus::done, JobStatus::interrupted, JobStatus::failed})
    if (status == name_of(st)) e.status = st;
  e.complete = r.boolean("complete", false);
  e.objective = number_or_null(r, "objective");
  e.mse = number_or_null(r, "mse");
  e.chattering = number_or_null(r, "chattering");
  e.validation_objective = number_or_null(r, "validation_objective");
  e.validation_mse = number_or_null(r, "validation_mse");
  const nlohmann::json evals = r.has("evaluations") ? r.raw("evaluations") : nlohmann::json();
  if (!evals.is_null()) {
    if (!evals.is_number_integer()) r.fail("evaluations", "is " + json_type_name(evals) + " (expected an integer or null)");
    e.evaluations = evals.get<long>();
  }
  e.wall_time_s = number_or_null(r, "wall_time_s");
  e.file = string_or_null(r, "file");
  if (e.status == JobStatus::failed) {
    e.error = req_string(r, "error");
  } else if (r.has("error")) {
    r.fail("error", std::string("is there, but the status is \"") + status + "\" (expected an error for failed jobs only)");
  }
  r.finish();
  return e;
}

BatchSummary batch_summary_from_json(const nlohmann::json& j, const std::string& file) {
  if (!j.is_array()) throw ConfigError(file + ": /: is " + json_type_name(j) + " (expected an array of jobs, the summary.json that `ehstune batch` writes)");
  BatchSummary s;
  for (std::size_t i = 0; i < j.size(); ++i) s.jobs.push_back(batch_summary_entry_from_json(j[i], file, "/" + std::to_string(i)));
  return s;
}

void to_json(nlohmann::json& j, const BatchSummary& s) { j = to_json(s); }
void from_json(const nlohmann::json& j, BatchSummary& s) { s = batch_summary_from_json(j); }

nlohmann::json summary_json(const Batch& b, const BatchReport& r) { return to_json(batch_summary(b, r)); }

std::string summary_markdown(const Batch& b, const BatchReport& r) {
  std::string s = "# Batch " + (b.file.empty() ? b.out_dir : b.file) + "\n\n";
  s += std::to_string(b.jobs.size()) + " jobs: " + std::to_string(r.count(JobStatus::done)) + " done, " +
       std::to_string(r.count(JobStatus::skipped)) + " skipped (up to date), " +
       std::to_string(r.count(JobStatus::interrupted)) + " interrupted, " + std::to_string(r.count(JobStatus::pending)) +
       " not run, " + std::to_string(r.count(JobStatus::failed)) + " failed.\n\n";
  const BatchSummary sum = batch_summary(b, r);
  std::vector<ResultRow> rows;
  std::vector<std::vector<std::string>> cells;
  for (std::size_t i = 0; i < sum.jobs.size(); ++i) {
    const BatchSummaryEntry& e = sum.jobs[i];
    std::string status = name_of(e.status);
    if (e.error) status += ": " + *e.error;
    cells.push_back({e.job, e.config, e.method, std::to_string(e.seed), std::to_string(e.starts), status, cell(e.mse),
                     cell(e.validation_mse), cell(e.objective),
                     e.evaluations ? std::to_string(*e.evaluations) : cell(nlohmann::json()), cell(e.wall_time_s, 3),
                     e.file ? *e.file : cell(nlohmann::json())});
    if (i < r.jobs.size() && r.jobs[i].result) rows.push_back({b.jobs[i].name, *r.jobs[i].result});
  }
  s += markdown_table({"job", "config", "method", "seed", "starts", "status", "MSE train (m²)", "MSE validation (m²)",
                       "objective", "evaluations", "wall time (s)", "file"},
                      cells);
  if (!rows.empty()) s += "\n## Results\n\n" + results_table(rows);
  return s;
}

}  // namespace ehs
