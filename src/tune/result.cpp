#include "ehs/tune/result.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ehs/config/document_reader.hpp"

namespace ehs {

using json = nlohmann::json;

namespace {

// --- writing ---

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json point_json(const PointResult& p) {
  json j;
  j["objective"] = finite_or_null(p.objective);
  if (p.objective_nominal) j["objective_nominal"] = finite_or_null(*p.objective_nominal);
  j["metrics"] = to_json(p.metrics);
  if (!p.scenarios.empty()) {
    json per = json::array();
    for (const auto& s : p.scenarios) per.push_back({{"name", s.name}, {"metrics", to_json(s.metrics)}});
    j["scenarios"] = per;
  }
  if (p.fuzzy) j["fuzzy"] = to_json(*p.fuzzy);
  if (p.all_diverged) j["all_diverged"] = *p.all_diverged;
  if (p.improvement_vs_start) j["improvement_vs_start"] = *p.improvement_vs_start;
  if (p.ratio_to_reference) j["ratio_to_reference"] = *p.ratio_to_reference;
  return j;
}

json spread_json(const Spread& s) {
  json vals = json::array();
  for (double x : s.values) vals.push_back(finite_or_null(x));
  return {{"median", finite_or_null(s.median)}, {"min", finite_or_null(s.min)}, {"max", finite_or_null(s.max)},
          {"values", vals}};
}

json perturbed_json(const PerturbedPoint& p) {
  return {{"objective", spread_json(p.objective)}, {"mse", spread_json(p.mse)},
          {"chattering", spread_json(p.chattering)}, {"effort", spread_json(p.effort)},
          {"max_abs_e", spread_json(p.max_abs_e)}, {"any_diverged", p.any_diverged}};
}

const char* basis_name(ConstraintLimit::Basis b) {
  return b == ConstraintLimit::Basis::reference ? "reference" : b == ConstraintLimit::Basis::start ? "start" : "value";
}

json at_json(const ConstraintAt& a) {
  return {{"value", finite_or_null(a.value)}, {"margin", finite_or_null(a.margin)}, {"holds", a.holds}};
}

json step_json(const ContinuationStep& st) {
  return {{"level", st.level}, {"mse", finite_or_null(st.mse)}, {"chattering", finite_or_null(st.chattering)},
          {"feasible", st.feasible}, {"evaluations", st.evaluations}};
}

// --- reading: every member checked, a wrong document is a ConfigError naming the JSON path ---

using Reader = DocumentReader;
constexpr const char* kTuneWriter = "`ehstune tune`";

FuzzySpec read_fuzzy(const Reader& r, ControllerType ctrl) {
  return parse_fuzzy(JsonReader(r.raw(), r.file(), r.path()), ctrl);
}

PointResult read_point(const Reader& r, ControllerType ctrl) {
  PointResult p;
  p.objective = r.num("objective");
  p.objective_nominal = r.opt_num("objective_nominal");
  p.metrics = read_metrics(r.at("metrics"));
  if (r.has("scenarios")) {
    const Reader s = r.at("scenarios");
    for (std::size_t i = 0; i < s.size(); ++i)
      p.scenarios.push_back({s.at(i).str("name"), read_metrics(s.at(i).at("metrics"))});
  }
  if (r.has("fuzzy")) p.fuzzy = read_fuzzy(r.at("fuzzy"), ctrl);
  if (r.has("all_diverged")) p.all_diverged = r.boolean("all_diverged");
  p.improvement_vs_start = r.opt_num("improvement_vs_start");
  p.ratio_to_reference = r.opt_num("ratio_to_reference");
  return p;
}

Spread read_spread(const Reader& r) { return {r.num("median"), r.num("min"), r.num("max"), r.nums("values")}; }

PerturbedPoint read_perturbed(const Reader& r) {
  return {read_spread(r.at("objective")), read_spread(r.at("mse")),       read_spread(r.at("chattering")),
          read_spread(r.at("effort")),    read_spread(r.at("max_abs_e")), r.boolean("any_diverged")};
}

ConstraintAt read_at(const Reader& r) { return {r.num("value"), r.num("margin"), r.boolean("holds")}; }

ContinuationStep read_step(const Reader& x) {
  return {x.num("level"), x.num("mse"), x.num("chattering"), x.boolean("feasible"), x.integer<long>("evaluations")};
}

ReplicaAggregate read_aggregate(const Reader& r, const char* k) {
  const std::string s = r.str(k);
  for (ReplicaAggregate a : {ReplicaAggregate::median, ReplicaAggregate::mean, ReplicaAggregate::max})
    if (s == name_of(a)) return a;
  r.fail(k, "is \"" + s + "\", not a replica aggregate");
}

ConstraintLimit::Basis read_basis(const Reader& r) {
  const std::string s = r.str("basis");
  for (auto b : {ConstraintLimit::Basis::value, ConstraintLimit::Basis::reference, ConstraintLimit::Basis::start})
    if (s == basis_name(b)) return b;
  r.fail("basis", "is \"" + s + "\", not a constraint basis");
}

}  // namespace

bool is_tuned_result(const json& j) {
  return j.is_object() && j.contains("tool") && j.contains("tuned") && j["tuned"].is_object() &&
         j["tuned"].contains("metrics");
}

json to_json(const TuneResult& r) {
  json doc;
  doc["tool"] = {{"name", r.tool_name}, {"version", r.tool_version}};
  doc["complete"] = r.complete;
  doc["method"] = r.method;
  doc["seed"] = r.seed;
  doc["threads"] = r.threads;
  doc["starts"] = r.starts;
  doc["stop_criteria"] = {{"max_evals", r.stop.max_evals}, {"xtol_rel", r.stop.xtol_rel},
                          {"ftol_rel", r.stop.ftol_rel}, {"max_time_s", r.stop.max_time_s}};
  doc["config_file"] = r.config_file;
  doc["config_hash"] = r.config_hash;
  doc["config"] = r.config;
  doc["start"] = point_json(r.start);
  doc["tuned"] = point_json(r.tuned);
  doc["uncompensated"] = point_json(r.uncompensated);
  if (r.reference) doc["reference"] = point_json(*r.reference);
  if (r.replicas)
    doc["replicas"] = {{"count", r.replicas->count}, {"aggregate", name_of(r.replicas->aggregate)},
                       {"kv_relative", r.replicas->kv_relative}, {"tuned", perturbed_json(r.replicas->tuned)}};
  if (r.constraints) {
    json items = json::array();
    for (const auto& c : r.constraints->items) {
      json it = {{"name", c.name},         {"limit", c.limit},           {"start", at_json(c.start)},
                 {"tuned", at_json(c.tuned)}, {"basis", basis_name(c.basis)}, {"factor", c.factor}};
      if (c.reference) it["reference"] = at_json(*c.reference);
      items.push_back(it);
    }
    doc["constraints"] = {{"feasible", r.constraints->feasible},
                          {"relative_tolerance", r.constraints->relative_tolerance},
                          {"items", items}};
    doc["feasible"] = r.constraints->feasible;
  }
  if (const auto& f = r.fresh_perturbations) {
    json j = {{"count", f->count}, {"kv_relative", f->kv_relative}, {"tuned", perturbed_json(f->tuned)},
              {"start", perturbed_json(f->start)}};
    if (f->reference) j["reference"] = perturbed_json(*f->reference);
    if (f->tuned_ratio_to_reference) j["tuned_ratio_to_reference"] = *f->tuned_ratio_to_reference;
    if (f->median_vs_nominal) j["median_vs_nominal"] = *f->median_vs_nominal;
    doc["fresh_perturbations"] = j;
  }
  if (const auto& v = r.validation) {
    json j = {{"start", point_json(v->start)}, {"tuned", point_json(v->tuned)},
              {"uncompensated", point_json(v->uncompensated)}, {"generalization_gap", v->generalization_gap}};
    if (v->reference) j["reference"] = point_json(*v->reference);
    doc["validation"] = j;
  }
  json params = json::array();
  for (const auto& p : r.parameters)
    params.push_back({{"name", p.name}, {"lower", p.lower}, {"upper", p.upper}, {"start", p.start}, {"tuned", p.tuned}});
  doc["parameters"] = params;
  doc["evaluations"] = r.evaluations;
  json per_start = json::array();
  for (const auto& s : r.per_start)
    per_start.push_back(
        {{"start", s.start}, {"objective", s.objective}, {"evaluations", s.evaluations}, {"stop_reason", s.stop_reason}});
  doc["per_start"] = per_start;
  doc["stop_reason"] = r.stop_reason;
  json h = json::array();
  for (const auto& hp : r.history) h.push_back({hp.evaluation, hp.best});
  doc["history"] = h;  // [evaluation, objective]
  const KvSensitivity& s = r.sensitivity;
  doc["sensitivity"] = {{"parameter", s.parameter}, {"relative_perturbations", s.relative_perturbations},
                        {"mse", s.mse},             {"mse_min", s.mse_min},
                        {"mse_max", s.mse_max},     {"mse_nominal", s.mse_nominal},
                        {"relative_spread", s.relative_spread}};
  if (const auto& c = r.continuation) {
    json steps = json::array();
    for (const auto& st : c->steps) steps.push_back(step_json(st));
    doc["continuation"] = {{"levels", c->levels}, {"uncompensated_chattering", c->uncompensated_chattering},
                           {"steps", steps}};
    if (const auto& f = c->from_start) {
      json fs = step_json(*f);
      fs["returned"] = c->from_start_returned;
      doc["continuation"]["from_start"] = fs;
    }
  }
  if (const auto& c = r.ceres_continuation) {
    json steps = json::array();
    for (const auto& st : c->stages)
      steps.push_back({{"horizon_s", st.horizon_s}, {"objective", finite_or_null(st.objective)},
                       {"evaluations", st.evaluations}});
    doc["ceres_continuation"] = {{"first_horizon_s", c->first_horizon_s}, {"factor", c->factor}, {"stages", steps}};
  }
  doc["wall_time_s"] = r.wall_time_s;
  return doc;
}

void to_json(json& j, const TuneResult& r) { j = to_json(r); }
void from_json(const json& j, TuneResult& r) { r = tune_result_from_json(j); }

TuneResult tune_result_from_json(const json& j, const std::string& file) {
  if (!is_tuned_result(j))
    throw ConfigError(file + ": /: is not an ehstune result (expected the JSON that `ehstune tune` writes)");
  const Reader d(j, file, "", kTuneWriter);
  TuneResult r;
  const Reader tool = d.at("tool");
  r.tool_name = tool.str("name");
  r.tool_version = tool.str("version");
  r.complete = d.boolean("complete");
  r.method = d.str("method");
  r.seed = d.integer<std::uint64_t>("seed");
  r.threads = d.integer<int>("threads");
  r.starts = d.integer<int>("starts");
  const Reader sc = d.at("stop_criteria");
  r.stop = {sc.integer<int>("max_evals"), sc.num("xtol_rel"), sc.num("ftol_rel"), sc.num("max_time_s")};
  r.config_file = d.str("config_file");
  r.config_hash = d.str("config_hash");
  r.config = d.at("config").raw();
  const bool fl = r.config.contains("/controller/type"_json_pointer) &&
                  r.config["controller"]["type"] == name_of(ControllerType::fl);
  const ControllerType ctrl = fl ? ControllerType::fl : ControllerType::sm;
  r.start = read_point(d.at("start"), ctrl);
  r.tuned = read_point(d.at("tuned"), ctrl);
  r.uncompensated = read_point(d.at("uncompensated"), ctrl);
  if (d.has("reference")) r.reference = read_point(d.at("reference"), ctrl);
  if (d.has("replicas")) {
    const Reader rp = d.at("replicas");
    r.replicas = ReplicaSummary{rp.integer<int>("count"), read_aggregate(rp, "aggregate"), rp.nums("kv_relative"),
                                read_perturbed(rp.at("tuned"))};
  }
  if (d.has("constraints")) {
    const Reader c = d.at("constraints");
    ConstraintSummary cs{c.boolean("feasible"), c.num("relative_tolerance"), {}};
    const Reader items = c.at("items");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Reader it = items.at(i);
      ConstraintItem ci{it.str("name"), it.num("limit"), read_basis(it), it.num("factor"),
                        read_at(it.at("start")), read_at(it.at("tuned")), std::nullopt};
      if (it.has("reference")) ci.reference = read_at(it.at("reference"));
      cs.items.push_back(ci);
    }
    r.constraints = cs;
  }
  if (d.has("fresh_perturbations")) {
    const Reader f = d.at("fresh_perturbations");
    FreshPerturbations fp{f.integer<int>("count"), f.nums("kv_relative"), read_perturbed(f.at("tuned")),
                          read_perturbed(f.at("start")), std::nullopt, f.opt_num("tuned_ratio_to_reference"),
                          f.opt_num("median_vs_nominal")};
    if (f.has("reference")) fp.reference = read_perturbed(f.at("reference"));
    r.fresh_perturbations = fp;
  }
  if (d.has("validation")) {
    const Reader v = d.at("validation");
    ValidationSummary vs{read_point(v.at("start"), ctrl), read_point(v.at("tuned"), ctrl),
                         read_point(v.at("uncompensated"), ctrl), std::nullopt, v.num("generalization_gap")};
    if (v.has("reference")) vs.reference = read_point(v.at("reference"), ctrl);
    r.validation = vs;
  }
  const Reader ps = d.at("parameters");
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Reader p = ps.at(i);
    r.parameters.push_back({p.str("name"), p.num("lower"), p.num("upper"), p.num("start"), p.num("tuned")});
  }
  r.evaluations = d.integer<long>("evaluations");
  const Reader pst = d.at("per_start");
  for (std::size_t i = 0; i < pst.size(); ++i) {
    const Reader s = pst.at(i);
    r.per_start.push_back({s.integer<std::size_t>("start"), s.num("objective"), s.integer<long>("evaluations"),
                           s.str("stop_reason")});
  }
  r.stop_reason = d.str("stop_reason");
  const Reader h = d.at("history");
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Reader p = h.at(i);
    if (p.size() != 2 || !p.at(std::size_t{0}).raw().is_number_integer()) p.fail("", "is not [evaluation, objective]");
    r.history.push_back({p.at(std::size_t{0}).raw().get<int>(), p.at(std::size_t{1}).num()});
  }
  const Reader s = d.at("sensitivity");
  r.sensitivity = {s.str("parameter"), s.nums("relative_perturbations"), s.nums("mse"), s.num("mse_min"),
                   s.num("mse_max"),   s.num("mse_nominal"),             s.num("relative_spread")};
  if (d.has("continuation")) {
    const Reader c = d.at("continuation");
    ContinuationSummary cs;
    cs.levels = c.integer<int>("levels");
    cs.uncompensated_chattering = c.num("uncompensated_chattering");
    const Reader st = c.at("steps");
    for (std::size_t i = 0; i < st.size(); ++i) cs.steps.push_back(read_step(st.at(i)));
    if (c.has("from_start")) {
      cs.from_start = read_step(c.at("from_start"));
      cs.from_start_returned = c.at("from_start").boolean("returned");
    }
    r.continuation = cs;
  }
  if (d.has("ceres_continuation")) {
    const Reader c = d.at("ceres_continuation");
    CeresContinuationSummary cs{c.num("first_horizon_s"), c.num("factor"), {}};
    const Reader st = c.at("stages");
    for (std::size_t i = 0; i < st.size(); ++i) {
      const Reader x = st.at(i);
      cs.stages.push_back({x.num("horizon_s"), x.num("objective"), x.integer<long>("evaluations")});
    }
    r.ceres_continuation = cs;
  }
  r.wall_time_s = d.num("wall_time_s");
  return r;
}

Config TuneResult::parsed_config() const { return parse_config(config, config_file); }

std::optional<FuzzySpec> TuneResult::start_fuzzy(const std::string& result_file, std::string* how) const {
  if (start.fuzzy) {
    if (how) *how = "the result's stored start set";
    return start.fuzzy;
  }
  return rebuild_start_set(*this, result_file, how);
}

std::string TuneResult::brief_report() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %s, MSE %.6g -> %.6g (%.2f %% better), chattering %.4g -> %.4g V/s, %ld evaluations, %.2f s",
                method.c_str(), complete ? "done" : "INTERRUPTED", start.metrics.mse, tuned.metrics.mse,
                100.0 * tuned.improvement_vs_start.value_or(0.0), start.metrics.chattering, tuned.metrics.chattering,
                evaluations, wall_time_s);
  return buf;
}

}  // namespace ehs
