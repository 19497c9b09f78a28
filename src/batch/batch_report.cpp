#include "ehs/batch/batch_report.hpp"

#include <algorithm>

namespace ehs {

const char* name_of(JobStatus s) {
  switch (s) {
    case JobStatus::pending: return "pending";
    case JobStatus::skipped: return "skipped";
    case JobStatus::done: return "done";
    case JobStatus::interrupted: return "interrupted";
    case JobStatus::failed: return "failed";
  }
  return "?";
}

std::size_t BatchReport::count(JobStatus s) const {
  return static_cast<std::size_t>(std::count_if(jobs.begin(), jobs.end(), [&](const JobOutcome& o) { return o.status == s; }));
}

std::vector<std::size_t> unfinished_jobs(const BatchReport& r) {
  std::vector<std::size_t> v;
  for (std::size_t i = 0; i < r.jobs.size(); ++i)
    if (r.jobs[i].status != JobStatus::done && r.jobs[i].status != JobStatus::skipped) v.push_back(i);
  return v;
}

std::string unfinished_list(const Batch& b, const BatchReport& r, const std::vector<std::size_t>& idx) {
  std::string s;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const auto& o = r.jobs[idx[k]];
    s += (k ? ", " : "") + b.jobs[idx[k]].name + " (" + name_of(o.status) +
         (o.error.empty() ? std::string() : ": " + o.error) + ")";
  }
  return s;
}

void rethrow_first_error(const BatchReport& r) {
  for (const auto& j : r.jobs)
    if (j.error_ptr) std::rethrow_exception(j.error_ptr);
}


}  // namespace ehs
