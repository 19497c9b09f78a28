#include "ehs/batch/pareto_batch.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "batch_text.hpp"
#include "ehs/config/json_reader.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/eval/parameterization.hpp"

namespace ehs {

namespace fs = std::filesystem;
using namespace batch_text;

std::vector<double> pareto_weights(int k, double w_max) {
  std::vector<double> w{0.0};
  if (k < 2) return w;
  if (k == 2) {
    w.push_back(w_max);
    return w;
  }
  for (int i = 0; i < k - 1; ++i) w.push_back(w_max / 1000.0 * std::pow(1000.0, static_cast<double>(i) / (k - 2)));
  w.back() = w_max;
  return w;
}

namespace {

Metrics start_metrics(const Config& c, int threads) {
  if (!c.fuzzy) throw ConfigError(c.file + ": /fuzzy: missing (expected a fuzzy section to start the tuning from)");
  const Evaluator ev(Parameterization::none(), training_scenarios(c), objective_spec(c), threads);
  const std::vector<Metrics> ms = ev.evaluate_spec(&*c.fuzzy);
  return mean_metrics(ms.data(), ms.size());
}

double w_max_of(const Config& c, const Metrics& m) {
  if (!(m.chattering > 0) || !std::isfinite(m.chattering) || !std::isfinite(m.mse))
    throw ConfigError(c.file + ": /fuzzy: the start point's chattering is " + g(m.chattering) +
                      " V/s, so no default weight follows from it (expected --w-max W)");
  return 10.0 * m.mse / m.chattering;
}

}  // namespace

double default_w_max(const Config& c, int threads) { return w_max_of(c, start_metrics(c, threads)); }

ParetoPlan plan_pareto(const std::string& config_file, const ParetoOptions& o) {
  if (!is_method(o.method)) throw ConfigError(unknown_method_message(o.method));
  if (o.weights < 2) throw ConfigError("--weights: is " + std::to_string(o.weights) + " (expected an integer >= 2)");
  if (!(o.w_max >= 0) || !std::isfinite(o.w_max))
    throw ConfigError("--w-max: is " + g(o.w_max) + " (expected a finite number > 0, or 0 for the default)");
  ParetoPlan p;
  p.config_file = config_file;
  p.options = o;
  const Config base = load_config(config_file);
  const Metrics m = start_metrics(base, o.threads);
  p.start_mse = m.mse;
  p.start_chattering = m.chattering;
  p.w_max_derived = !(o.w_max > 0);
  p.w_max = p.w_max_derived ? w_max_of(base, m) : o.w_max;
  p.weights = pareto_weights(o.weights, p.w_max);
  const std::string stem = fs::path(config_file).stem().string();
  p.batch.out_dir = o.out_dir.empty() ? (fs::path("results") / "pareto" / (stem + "." + o.method)).string() : o.out_dir;
  StopCriteria stop;
  stop.max_evals = o.max_evals;
  stop.xtol_rel = o.xtol_rel;
  stop.ftol_rel = o.ftol_rel;
  for (std::size_t i = 0; i < p.weights.size(); ++i) {
    const nlohmann::json ov = {{"tuning", {{"w_chattering", p.weights[i]}}}};
    p.batch.jobs.push_back(make_job(config_file, ov, o.method, o.seed, o.starts, stop,
                                    stem + "." + o.method + ".w" + std::to_string(i), ""));
  }
  return p;
}

std::vector<bool> non_dominated(const std::vector<std::pair<double, double>>& pts) {
  auto finite = [](const std::pair<double, double>& q) { return std::isfinite(q.first) && std::isfinite(q.second); };
  std::vector<bool> front(pts.size(), false);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!finite(pts[i])) continue;
    bool dominated = false;
    for (std::size_t k = 0; k < pts.size() && !dominated; ++k) {
      if (k == i || !finite(pts[k])) continue;
      dominated = pts[k].first <= pts[i].first && pts[k].second <= pts[i].second &&
                  (pts[k].first < pts[i].first || pts[k].second < pts[i].second);
    }
    front[i] = !dominated;
  }
  return front;
}

namespace {

// The Pareto document's readers (pareto_*: a unity build merges this file with
// batch_summary.cpp, whose readers word their messages for summary.json).
constexpr const char* kExpectedPareto = ", as `ehstune pareto` writes it";

const nlohmann::json& pareto_member(JsonReader& r, const char* k, const std::string& expected) {
  if (!r.has(k)) r.fail_missing(k, expected + kExpectedPareto);
  return r.raw(k);
}
std::string pareto_req_string(JsonReader& r, const char* k) {
  const nlohmann::json& v = pareto_member(r, k, "a string");
  if (!v.is_string()) r.fail(k, "is " + json_type_name(v) + " (expected a string" + kExpectedPareto + ")");
  return v.get<std::string>();
}
/// A number; null reads as NaN (a NaN is written as null).
double pareto_req_number(JsonReader& r, const char* k) {
  const nlohmann::json& v = pareto_member(r, k, "a number");
  if (v.is_null()) return NAN;
  if (!v.is_number()) r.fail(k, "is " + json_type_name(v) + " (expected a number" + kExpectedPareto + ")");
  return v.get<double>();
}
std::optional<double> pareto_number_or_null(JsonReader& r, const char* k) {
  const nlohmann::json& v = pareto_member(r, k, "a number or null");
  if (v.is_null()) return std::nullopt;
  return pareto_req_number(r, k);
}
bool pareto_req_bool(JsonReader& r, const char* k) {
  pareto_member(r, k, "true or false");
  return r.boolean(k, false);
}
long long pareto_req_integer(JsonReader& r, const char* k, long long lo, long long hi) {
  const nlohmann::json& v = pareto_member(r, k, "an integer");
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
    r.fail(k, "is " + (v.is_number() ? v.dump() : json_type_name(v)) + " (expected an integer from " + std::to_string(lo) +
                  " to " + std::to_string(hi) + kExpectedPareto + ")");
  return v.get<long long>();
}

}  // namespace

ParetoDocument pareto_document(const ParetoPlan& p, const BatchReport& r) {
  const Batch& b = p.batch;
  ParetoDocument d;
  std::vector<std::pair<double, double>> pts;
  d.complete = true;
  for (std::size_t i = 0; i < b.jobs.size(); ++i) {
    const std::optional<TuneResult>& res = i < r.jobs.size() ? r.jobs[i].result : std::nullopt;
    ParetoPoint pt;
    pt.job = b.jobs[i].name;
    pt.w = p.weights[i];
    if (res) {
      pt.mse = finite_or_none(res->tuned.metrics.mse);
      pt.chattering = finite_or_none(res->tuned.metrics.chattering);
      pt.effort = finite_or_none(res->tuned.metrics.effort);
      pt.objective = finite_or_none(res->tuned.objective);
      pt.complete = res->complete;
      pt.file = relative_to(r.jobs[i].file, b.out_dir);
    }
    d.complete &= pt.complete;
    pts.push_back({pt.mse.value_or(NAN), pt.chattering.value_or(NAN)});
    d.points.push_back(std::move(pt));
  }
  const std::vector<bool> front = non_dominated(pts);
  for (std::size_t i = 0; i < d.points.size(); ++i) d.points[i].on_front = front[i];
  const ParetoOptions& o = p.options;
  d.config = p.config_file;
  d.method = o.method;
  d.seed = o.seed;
  d.starts = o.starts;
  d.max_evals = o.max_evals;
  d.w_max = p.w_max;
  d.w_max_source = p.w_max_derived ? "10 * MSE / chattering of the start point" : "--w-max";
  d.start_mse = p.start_mse;
  d.start_chattering = p.start_chattering;
  return d;
}

nlohmann::json to_json(const ParetoDocument& d) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& pt : d.points)
    points.push_back({{"job", pt.job},
                      {"w", pt.w},
                      {"mse", or_null(pt.mse)},
                      {"chattering", or_null(pt.chattering)},
                      {"effort", or_null(pt.effort)},
                      {"objective", or_null(pt.objective)},
                      {"complete", pt.complete},
                      {"file", or_null(pt.file)},
                      {"on_front", pt.on_front}});
  return {{"config", d.config},
          {"method", d.method},
          {"seed", d.seed},
          {"starts", d.starts},
          {"max_evals", d.max_evals},
          {"w_max", d.w_max},
          {"w_max_source", d.w_max_source},
          {"start", {{"mse", d.start_mse}, {"chattering", d.start_chattering}}},
          {"complete", d.complete},
          {"points", points}};
}

ParetoDocument pareto_document_from_json(const nlohmann::json& j, const std::string& file) {
  JsonReader r(j, file, "");
  ParetoDocument d;
  d.config = pareto_req_string(r, "config");
  d.method = pareto_req_string(r, "method");
  pareto_member(r, "seed", "an unsigned integer");
  d.seed = r.unsigned_integer("seed", 0);
  d.starts = static_cast<int>(pareto_req_integer(r, "starts", 1, 1000000));
  d.max_evals = static_cast<int>(pareto_req_integer(r, "max_evals", 0, 2147483647));
  d.w_max = pareto_req_number(r, "w_max");
  d.w_max_source = pareto_req_string(r, "w_max_source");
  pareto_member(r, "start", "an object");
  JsonReader st = r.object("start");
  d.start_mse = pareto_req_number(st, "mse");
  d.start_chattering = pareto_req_number(st, "chattering");
  st.finish();
  d.complete = pareto_req_bool(r, "complete");
  const nlohmann::json& pts = pareto_member(r, "points", "an array");
  if (!pts.is_array()) r.fail("points", "is " + json_type_name(pts) + " (expected an array" + kExpectedPareto + ")");
  for (std::size_t i = 0; i < pts.size(); ++i) {
    JsonReader q(pts[i], file, "/points/" + std::to_string(i));
    ParetoPoint pt;
    pt.job = pareto_req_string(q, "job");
    pt.w = pareto_req_number(q, "w");
    pt.mse = pareto_number_or_null(q, "mse");
    pt.chattering = pareto_number_or_null(q, "chattering");
    pt.effort = pareto_number_or_null(q, "effort");
    pt.objective = pareto_number_or_null(q, "objective");
    pt.complete = pareto_req_bool(q, "complete");
    const nlohmann::json& f = pareto_member(q, "file", "a string or null");
    if (!f.is_null() && !f.is_string()) q.fail("file", "is " + json_type_name(f) + " (expected a string or null" + kExpectedPareto + ")");
    if (f.is_string()) pt.file = f.get<std::string>();
    pt.on_front = pareto_req_bool(q, "on_front");
    q.finish();
    d.points.push_back(std::move(pt));
  }
  r.finish();
  return d;
}

void to_json(nlohmann::json& j, const ParetoDocument& d) { j = to_json(d); }
void from_json(const nlohmann::json& j, ParetoDocument& d) { d = pareto_document_from_json(j); }

std::string ParetoDocument::brief_report() const {
  std::size_t on = 0;
  double mse_lo = INFINITY, mse_hi = -INFINITY, ch_lo = INFINITY, ch_hi = -INFINITY;
  for (const auto& pt : points) {
    if (!pt.on_front || !pt.mse || !pt.chattering) continue;
    ++on;
    mse_lo = std::min(mse_lo, *pt.mse), mse_hi = std::max(mse_hi, *pt.mse);
    ch_lo = std::min(ch_lo, *pt.chattering), ch_hi = std::max(ch_hi, *pt.chattering);
  }
  std::string s = "pareto: " + config + ", " + method + ": " + std::to_string(points.size()) + " weights, " +
                  std::to_string(on) + " on the front, " + (complete ? "complete" : "INCOMPLETE") + "\n";
  s += on ? "front: MSE " + g(mse_lo) + " to " + g(mse_hi) + " m², chattering " + g(ch_lo) + " to " + g(ch_hi) + " V/s\n"
          : std::string("front: empty (no job has a finite result)\n");
  return s;
}

nlohmann::json pareto_json(const ParetoPlan& p, const BatchReport& r) { return to_json(pareto_document(p, r)); }

std::string pareto_markdown(const ParetoDocument& d) {
  std::string s = "# Pareto front: " + d.config + ", " + d.method + "\n\nMSE against chattering for " +
                  std::to_string(d.points.size()) + " weights w of the chattering term (w_max " + g(d.w_max, 5) +
                  "; start point: MSE " + g(d.start_mse, 5) + " m², chattering " + g(d.start_chattering, 5) +
                  " V/s). On the front: not dominated in (MSE, chattering).\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& pt : d.points)
    rows.push_back({g(pt.w, 4), cell(pt.mse), cell(pt.chattering), cell(pt.effort), cell(pt.objective),
                    pt.on_front ? "yes" : "", pt.complete ? "yes" : "no", pt.file ? *pt.file : cell(nlohmann::json())});
  s += markdown_table({"w (m² per V/s)", "MSE (m²)", "chattering (V/s)", "effort (V²)", "objective", "on front",
                       "complete", "file"},
                      rows);
  return s;
}

std::string pareto_markdown(const nlohmann::json& pj) { return pareto_markdown(pareto_document_from_json(pj)); }

std::pair<std::string, std::string> write_pareto(const ParetoPlan& p, const BatchReport& r) {
  const ParetoDocument d = pareto_document(p, r);
  const std::string fj = (fs::path(p.batch.out_dir) / "pareto.json").string();
  const std::string fm = (fs::path(p.batch.out_dir) / "pareto.md").string();
  write_file_atomic(fj, to_json(d).dump(2) + "\n");
  write_file_atomic(fm, pareto_markdown(d));
  return {fj, fm};
}


}  // namespace ehs
