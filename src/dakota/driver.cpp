#include "ehs/dakota/driver.hpp"

#include "ehs/io/input_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <map>
#include <set>
#include <sstream>

#include "ehs/core/format.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/tune/tuner.hpp"

namespace ehs::dakota {

namespace {

/// The metric responses, in the order `--list` shows them.
const char* const kMetrics[] = {"mse", "rmse", "std_x", "max_abs_e", "iae", "effort", "chattering",
                                "max_abs_u", "samples", "diverged", "diverged_at_s"};

double metric_value(const Metrics& m, const std::string& name) {
  if (name == "mse") return m.mse;
  if (name == "rmse") return m.rmse;
  if (name == "std_x") return m.std_x;
  if (name == "max_abs_e") return m.max_abs_e;
  if (name == "iae") return m.iae;
  if (name == "effort") return m.effort;
  if (name == "chattering") return m.chattering;
  if (name == "max_abs_u") return m.max_abs_u;
  if (name == "samples") return static_cast<double>(m.samples);
  if (name == "diverged") return m.diverged ? 1.0 : 0.0;
  if (name == "diverged_at_s") return m.diverged_at_s;
  return NAN;
}

/// "plant.kv" -> /plant/kv ("fuzzy.outputs.6" -> /fuzzy/outputs/6); false for a malformed key.
bool dotted_pointer(const std::string& key, nlohmann::json::json_pointer& ptr) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos) return false;
  std::string p;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) p += "/" + pointer_escape(part);
  try {
    ptr = nlohmann::json::json_pointer(p);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

/// Every numeric leaf of `j` by dotted key (for "did you mean").
void numeric_keys(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
  if (j.is_number()) {
    out.push_back(prefix);
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) numeric_keys(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) numeric_keys(j[i], prefix + "." + std::to_string(i), out);
  }
}

/// A finite decimal number (strtod alone would also take hex, "inf" and "nan").
bool parse_number(const std::string& s, double& v) {
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

std::string list_names(const std::vector<std::string>& v, std::size_t max) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < max; ++i) s += (i ? ", " : "") + v[i];
  if (v.size() > max) s += ", ...";
  return s;
}

[[noreturn]] void fail_at(const std::string& file, std::size_t line, const std::string& what) {
  throw ConfigError(file + ":" + std::to_string(line) + ": " + what);
}

/// One parameter set, validated and ready to simulate.
struct Job {
  Config config;
  std::vector<const Request*> active;  ///< ASV value requests, in order
  bool validation = false;             ///< a validation_ response is requested
  std::string label;                   ///< "FILE (eval ID)" for notes
};

}  // namespace

std::string dakota_identifier(const std::string& name) {
  std::string s;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name.compare(i, 3, "]-[") == 0) {
      s += '_';
      i += 2;
    } else if (name[i] == '[') {
      s += '_';
    } else if (name[i] != ']') {
      s += name[i];
    }
  }
  return s;
}

Driver::Driver(Config base, DriverOptions o) : base_(std::move(base)), opt_(o), resolved_(to_json(base_)) {
  if (opt_.threads < 1) opt_.threads = 1;
  if (base_.fuzzy) {
    par_.emplace(*base_.fuzzy, base_.tuning, base_.file);
    raw_names_ = par_->names();
    for (const auto& n : raw_names_) names_.push_back(dakota_identifier(n));
  }
}

std::vector<std::string> Driver::response_names() const {
  std::vector<std::string> v{"objective"};
  for (const char* m : kMetrics) v.push_back(m);
  if (!base_.validation.empty()) {
    v.push_back("validation_objective");
    for (const char* m : kMetrics) v.push_back(std::string("validation_") + m);
  }
  return v;
}

std::string Driver::variables_block(const std::string& config_arg) const {
  std::ostringstream os;
  os << "# Dakota variables for `ehstune dakota-driver --config " << config_arg << "`\n";
  if (!par_) {
    os << "# " << config_arg << " has no fuzzy section, so no free parameters: vary numeric config keys by their\n"
       << "# dotted names, e.g. 'plant.kv' (" << format_g(base_.spec.plant.kv, 6) << ") and 'plant.Ps' ("
       << format_g(base_.spec.plant.Ps, 6) << ").\n";
  } else {
    const auto& p = *par_;
    os << "# The " << p.dim() << " free values of its fuzzy section (tuning.symmetry "
       << (base_.tuning.odd ? "odd" : "free") << "; centres as increments c_k - c_(k-1),\n"
       << "# so any point inside the bounds gives sorted centres). initial_point: the config's own set;\n"
       << "# bounds: its tuning bounds (4x the start's outermost centre / largest output unless set).\n"
       << "variables\n"
       << "  continuous_design = " << p.dim() << "\n";
    auto row = [&](const char* key, auto value_of) {
      os << "    " << key;
      for (std::size_t i = 0; i < p.dim(); ++i) os << "  " << value_of(i);
      os << "\n";
    };
    row("descriptors  ", [&](std::size_t i) { return "'" + names_[i] + "'"; });
    row("initial_point", [&](std::size_t i) { return format_g(p.start()[i], 17); });
    row("lower_bounds ", [&](std::size_t i) { return format_g(p.lower()[i], 17); });
    row("upper_bounds ", [&](std::size_t i) { return format_g(p.upper()[i], 17); });
    os << "# Numeric config keys are variables too, by their dotted names: e.g. 'plant.kv' (" << format_g(base_.spec.plant.kv, 6)
       << "), 'plant.Ps' (" << format_g(base_.spec.plant.Ps, 6) << ").\n";
  }
  os << "# Responses (descriptors):";
  for (const auto& r : response_names()) os << " " << r;
  os << "\n";
  return os.str();
}

Config Driver::config_for(const ParameterSet& s, const std::string& file) const {
  std::map<std::size_t, double> free;  // parameter index -> value
  nlohmann::json j = resolved_;
  struct Override {
    std::string pointer;
    const Variable* var;
  };
  std::vector<Override> overrides;
  std::set<std::string> seen;
  for (const Variable& v : s.variables) {
    if (!seen.insert(v.descriptor).second)
      fail_at(file, v.line, "variable \"" + one_line(v.descriptor) + "\" appears twice (expected each descriptor once)");
    double x = 0;
    if (!parse_number(v.value, x))
      fail_at(file, v.line, "variable \"" + one_line(v.descriptor) + "\" is \"" + one_line(clip(v.value)) +
                                "\" (expected a finite number)");
    std::size_t idx = names_.size();
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (v.descriptor == names_[i] || v.descriptor == raw_names_[i]) idx = i;
    if (idx < names_.size()) {
      for (const auto& b : par_->blocks()) {
        // An increment c_k - c_(k-1) must stay positive so that the centres stay sorted.
        const bool increment = b.group != Parameterization::Group::outputs && (b.odd || idx != b.offset);
        if (idx >= b.offset && idx < b.offset + b.count && increment && !(x > 0))
          fail_at(file, v.line, "variable \"" + v.descriptor + "\" is " + one_line(v.value) + " (expected an increment " +
                                    raw_names_[idx] + " > 0, which keeps the centres sorted; `--list` gives the bounds)");
      }
      free[idx] = x;
      continue;
    }
    nlohmann::json::json_pointer ptr;
    bool found = false;
    try {
      found = dotted_pointer(v.descriptor, ptr) && j.contains(ptr) && j[ptr].is_number();
    } catch (const nlohmann::json::exception&) {  // "fuzzy.outputs.x": not an array index
      found = false;
    }
    if (found) {
      nlohmann::json& t = j[ptr];
      if (t.is_number_integer() || t.is_number_unsigned()) {
        if (x != std::floor(x) || x < 0 || x >= 18446744073709551616.0)
          fail_at(file, v.line, "variable \"" + v.descriptor + "\" is " + one_line(v.value) +
                                    " (expected a whole number >= 0: " + v.descriptor + " is an integer)");
        t = static_cast<std::uint64_t>(x);
      } else {
        t = x;
      }
      overrides.push_back({ptr.to_string(), &v});
      continue;
    }
    std::vector<std::string> candidates = names_;
    numeric_keys(resolved_, "", candidates);
    const std::string near = closest_name(v.descriptor, candidates);
    std::string expected = names_.empty() ? "" : "a free parameter (" + list_names(names_, names_.size()) + ") or ";
    fail_at(file, v.line, "variable descriptor \"" + one_line(v.descriptor) + "\" is neither a free parameter of " +
                              base_.file + " nor a numeric config key (expected " + expected +
                              "a dotted config key such as plant.kv; `ehstune dakota-driver --config " + base_.file +
                              " --list` prints them)" + (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
  }
  // A value the config rejects is reported at its variable's line when the message names its key.
  auto parse = [&](const nlohmann::json& cj) {
    try {
      return parse_config(cj, file);
    } catch (const ConfigError& e) {
      const std::string msg = e.what();
      for (const Override& o : overrides) {
        const std::string head = file + ": " + o.pointer + ": ";
        if (msg.rfind(head, 0) == 0)
          fail_at(file, o.var->line, "variable \"" + o.var->descriptor + "\": " + msg.substr(head.size()));
      }
      // A derived check (plant coefficients, horizon): the first variable under the path it names.
      const std::size_t at = msg.find(": ", file.size() + 2);
      const std::string where = msg.rfind(file + ": /", 0) == 0 && at != std::string::npos
                                    ? msg.substr(file.size() + 2, at - file.size() - 2)
                                    : std::string();
      std::vector<const Override*> under;
      for (const Override& o : overrides)
        if (!where.empty() && (where == "/" || o.pointer.rfind(where + "/", 0) == 0)) under.push_back(&o);
      if (under.size() == 1)
        fail_at(file, under[0]->var->line, "variable \"" + under[0]->var->descriptor + "\" gives " + msg.substr(file.size() + 2));
      if (!under.empty()) {
        std::string names;
        for (const Override* o : under)
          names += (names.empty() ? "" : ", ") + ("\"" + o->var->descriptor + "\" (line " + std::to_string(o->var->line) + ")");
        fail_at(file, under[0]->var->line, "variables " + names + " give " + msg.substr(file.size() + 2));
      }
      if (!overrides.empty())
        fail_at(file, overrides.front().var->line, "the variables of this set give " + msg.substr(std::min(msg.size(), file.size() + 2)));
      throw;
    }
  };
  Config c = overrides.empty() ? base_ : parse(j);
  if (!free.empty()) {
    const Parameterization par(*c.fuzzy, c.tuning, file);
    std::vector<double> x = par.from_spec(*c.fuzzy);
    for (const auto& [i, v] : free) x[i] = v;
    const FuzzySpec full = par.to_spec(x);
    FuzzySpec f = *c.fuzzy;
    for (const auto& b : par.blocks()) {
      bool touched = false;
      for (const auto& [i, v] : free) touched |= i >= b.offset && i < b.offset + b.count;
      if (!touched) continue;
      if (b.group == Parameterization::Group::centers_e) f.centers_e = full.centers_e;
      if (b.group == Parameterization::Group::centers_de) f.centers_de = full.centers_de;
      if (b.group == Parameterization::Group::outputs) f.outputs = full.outputs;
    }
    j["fuzzy"] = to_json(f);
    c = parse(j);  // validates the fuzzy section built from the values (sorted, distinct centres)
  }
  return c;
}

std::vector<EvalResults> Driver::evaluate(const ParamsFile& p, std::vector<std::string>* notes) const {
  const std::vector<std::string> responses = response_names();
  std::vector<Job> jobs;
  for (const ParameterSet& s : p.sets) {
    Job job;
    job.label = p.file + (s.eval_id.empty() ? "" : " (evaluation " + s.eval_id + ")");
    if (s.metadata > 0)
      fail_at(p.file, s.line, "requests " + std::to_string(s.metadata) +
                                  " response metadata field(s) (expected none: remove `metadata` from the Dakota responses block)");
    for (const Request& r : s.functions) {
      if (r.asv == 0) continue;  // inactive in this evaluation: not in the results file
      if (r.descriptor.empty())
        fail_at(p.file, r.line, "names no response (expected ASV_i:descriptor, written by Dakota 5.0 and later)");
      bool known = false;
      for (const auto& n : responses) known |= n == r.descriptor;
      if (!known) {
        const std::string near = closest_name(r.descriptor, responses);
        fail_at(p.file, r.line, "response descriptor \"" + one_line(r.descriptor) + "\" is not an ehstune response (expected one of " +
                                    list_names(responses, responses.size()) + ")" +
                                    (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
      }
      if (r.asv & Request::kHessian)
        fail_at(p.file, r.line, "response \"" + r.descriptor + "\" requests a Hessian (ASV " + std::to_string(r.asv) +
                                    ") (expected no_hessians in the Dakota responses block: ehstune returns values only)");
      if (r.asv & Request::kGradient)
        fail_at(p.file, r.line, "response \"" + r.descriptor + "\" requests a gradient (ASV " + std::to_string(r.asv) +
                                    ") (expected numerical_gradients or no_gradients in the Dakota responses block: "
                                    "ehstune returns values only)");
      job.active.push_back(&r);
      job.validation |= r.descriptor.rfind("validation_", 0) == 0;
    }
    job.config = config_for(s, p.file);
    jobs.push_back(std::move(job));
  }

  std::vector<EvalResults> out(jobs.size());
  std::vector<std::string> why(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  auto run_job = [&](std::size_t k, int threads) {
    try {
      const Job& job = jobs[k];
      const ObjectiveSpec obj = objective_spec(job.config);
      const FuzzySpec* f = job.config.fuzzy ? &*job.config.fuzzy : nullptr;
      const Evaluator ev(Parameterization::none(), training_scenarios(job.config), obj, threads);
      const std::vector<Metrics> ms = ev.evaluate_spec(f);
      const Metrics train = mean_metrics(ms.data(), ms.size());
      const double objective = ev.objective_of(ms);
      Metrics val;
      double val_objective = 0;
      if (job.validation) {
        const Evaluator vev(Parameterization::none(), validation_scenarios(job.config), obj, threads);
        const std::vector<Metrics> vs = vev.evaluate_spec(f);
        val = mean_metrics(vs.data(), vs.size());
        val_objective = vev.objective_of(vs);
      }
      EvalResults& r = out[k];
      if (opt_.fail_on_divergence && (train.diverged || val.diverged)) {
        r.failed = true;
        why[k] = std::string(train.diverged ? "a training" : "a validation") + " scenario diverged at " +
                 format_g(train.diverged ? train.diverged_at_s : val.diverged_at_s, 6) + " s";
        return;
      }
      for (const Request* q : job.active) {
        const std::string& n = q->descriptor;
        const bool v = n.rfind("validation_", 0) == 0;
        const std::string m = v ? n.substr(11) : n;
        const double value = m == "objective" ? (v ? val_objective : objective) : metric_value(v ? val : train, m);
        if (!std::isfinite(value)) {
          r.failed = true;
          r.values.clear();
          why[k] = "response " + n + " is not finite";
          return;
        }
        r.values.emplace_back(n, value);
      }
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  // A batch runs its sets in parallel, one thread each; a single set gives its threads to the
  // scenarios. Results are the same either way (the Evaluator is bit-identical for any count).
  if (jobs.size() > 1 && opt_.threads > 1) {
#pragma omp parallel for num_threads(opt_.threads) schedule(dynamic, 1)
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(jobs.size()); ++k) run_job(static_cast<std::size_t>(k), 1);
  } else {
    for (std::size_t k = 0; k < jobs.size(); ++k) run_job(k, opt_.threads);
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  if (notes)
    for (std::size_t k = 0; k < jobs.size(); ++k)
      if (out[k].failed) notes->push_back(jobs[k].label + ": " + why[k] + ": wrote FAIL");
  return out;
}

int run(const RunOptions& o, std::ostream& out, std::ostream& err) {
  std::string cfg = o.config;
  if (cfg.empty())
    if (const char* e = std::getenv("EHSTUNE_CONFIG")) cfg = e;
  if (cfg.empty())
    throw ConfigError("dakota-driver: no base config (expected --config BASE.json, or the EHSTUNE_CONFIG environment variable)");
  const Driver d(load_config(cfg), o.driver);
  if (o.list) {
    out << d.variables_block(cfg);
    return 0;
  }
  if (o.params.empty() || o.results.empty())
    throw ConfigError("dakota-driver: expected PARAMS RESULTS (Dakota appends them to the analysis driver's command), or --list");
  check_output_file(o.results, "dakota-driver: RESULTS");  // before any work: never a device or FIFO
  const ParamsFile p = read_params(o.params);
  std::vector<std::string> notes;
  const std::vector<EvalResults> r = d.evaluate(p, &notes);
  write_file_atomic(o.results, format_results(r, p.sets.size() > 1));
  for (const auto& n : notes) err << "ehstune dakota-driver: " << n << "\n";
  return 0;
}

}  // namespace ehs::dakota
