#include "simulate_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "ehs/config/enum_names.hpp"
#include "ehs/config/config.hpp"
#include "ehs/eval/evaluator.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"
#include "ehs/config/run_config.hpp"
#include "ehs/eval/parameterization.hpp"
#include "ehs/tune/tuner.hpp"

namespace ehs::cli {

namespace {

std::string trace_csv(const std::vector<ehs::TraceRow>& rows) {
  std::string out = "t,x,x_d,e,de,u,v,Ps,dx,ddx,dx_d,ddx_d,dddx_d\n";
  char buf[768];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf,
                  "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r.t, r.x,
                  r.x_d, r.e, r.de, r.u, r.v, r.Ps, r.dx, r.ddx, r.dx_d, r.ddx_d, r.dddx_d);
    out += buf;
  }
  return out;
}

std::string row_label(const Config& c) {
  if (!c.name.empty()) return c.name;
  return std::filesystem::path(c.file).stem().string();
}

}  // namespace

CLI::App* add_simulate_command(CLI::App& app, SimulateArgs& a) {
  auto* sim = app.add_subcommand("simulate", "Simulate one config; print its metrics as JSON");
  sim->add_option("config", a.config, "Config (or tuned result) JSON")->required();
  sim->add_option("--precision", a.precision,
                  "Evaluate the compensator as the exported float/q31/q15 C does (overrides fuzzy.precision)")
      ->check(CLI::IsMember({"double", "float", "q31", "q15"}));
  sim->add_option("--trace", a.trace, "Write the trace CSV (t,x,x_d,e,de,u,v,Ps,dx,ddx,dx_d,ddx_d,dddx_d) at the controller rate");
  return sim;
}

CLI::App* add_table_command(CLI::App& app, TableArgs& a) {
  auto* table = app.add_subcommand("table", "Simulate configs and print a Markdown table like the study's Table 1");
  table->add_option("configs", a.configs, "Configs, in row order")->required();
  return table;
}

int run_simulate(const SimulateArgs& a) {
  const std::string& file = a.config;
  const std::string& trace_file = a.trace;
  const nlohmann::json doc = ehs::read_json_file(file);
  const bool is_result = doc.is_object() && doc.contains("config") && doc.contains("tool");  // as parse_config
  Config c;
  if (a.precision.empty()) {
    c = ehs::parse_config(doc, file);
  } else {
    // As if the file said fuzzy.precision = P (so the same checks and messages apply).
    nlohmann::json d = doc;
    nlohmann::json& cfg = is_result ? d["config"] : d;
    if (!cfg.is_object() || !cfg.contains("fuzzy") || !cfg["fuzzy"].is_object())
      throw ehs::ConfigError(file + ": " + (is_result ? "/config" : "") + "/fuzzy: missing (expected a fuzzy section with --precision)");
    cfg["fuzzy"]["precision"] = a.precision;
    c = ehs::parse_config(d, file);
  }
  if (!c.scenarios_json.is_null()) {
    // Every scenario through the parallel evaluator; per-scenario metrics and the aggregates.
    if (!trace_file.empty()) throw ehs::ConfigError("--trace: a config with scenarios has no single trace (expected a config without \"scenarios\")");
    const ehs::ObjectiveSpec obj = ehs::objective_spec(c);
    nlohmann::json out;
    bool diverged = false;
    for (const auto* group : {&c.train, &c.validation}) {
      if (group->empty()) continue;
      std::vector<ehs::SimSpec> specs;
      for (const auto& s : *group) specs.push_back(s.spec);
      ehs::Evaluator ev(ehs::Parameterization::none(), specs, obj, 0);
      const auto ms = ev.evaluate_spec(c.fuzzy ? &*c.fuzzy : nullptr);
      nlohmann::json per = nlohmann::json::array();
      for (std::size_t i = 0; i < ms.size(); ++i) {
        per.push_back({{"name", (*group)[i].name}, {"metrics", ehs::to_json(ms[i])}});
        diverged |= ms[i].diverged;
      }
      const char* key = group == &c.train ? "train" : "validation";
      out[key] = {{"objective", ev.objective_of(ms)}, {"aggregate", ehs::name_of(c.scenarios.aggregate)},
                  {"mean", ehs::to_json(ehs::mean_metrics(ms.data(), ms.size()))}, {"scenarios", per}};
    }
    std::cout << out.dump() << "\n";
    return diverged ? 1 : 0;
  }
  ehs::Metrics m;
  if (!trace_file.empty()) {
    ehs::check_output_file(trace_file, "--trace");
    const std::size_t rows = c.spec.last_sample() + 1;
    if (rows > ehs::kMaxTraceRows)
      throw ehs::ConfigError(file + ": " + (is_result ? "/config" : "") + "/simulation/horizon_s: is " + ehs::format_g(c.spec.sim.horizon_s, 12) +
                             " s, so --trace would write " + std::to_string(rows) + " rows, over the limit of " +
                             std::to_string(ehs::kMaxTraceRows) + " (expected a shorter horizon_s, or no --trace)");
    std::vector<ehs::TraceRow> trace;
    m = ehs::run_config(c, trace);
    ehs::write_file_atomic(trace_file, trace_csv(trace));
  } else {
    m = ehs::run_config(c);
  }
  std::cout << ehs::to_json(m).dump() << "\n";
  return m.diverged ? 1 : 0;
}

int run_table(const TableArgs& a) {
  const std::vector<std::string>& files = a.configs;
  std::vector<Config> configs;
  for (const auto& f : files) configs.push_back(ehs::load_config(f));  // validate all first
  std::map<std::string, double> group_base;
  std::vector<std::vector<std::string>> rows;
  int rc = 0;
  for (const auto& c : configs) {
    const ehs::Metrics m = ehs::run_config(c);
    const auto& k = c.spec.controller;
    std::string group = ehs::name_of(k.type);
    if (k.type == ehs::ControllerType::sm) group += std::string(" (") + ehs::name_of(k.switching) + ")";
    std::string ctrl = group;
    if (c.fuzzy) ctrl += std::string(" + fuzzy ") + ehs::name_of(c.fuzzy->rules);
    std::string impr = "–";
    if (auto it = group_base.find(group); it == group_base.end()) {
      group_base[group] = m.mse;
    } else if (it->second > 0) {
      impr = ehs::format_g(100.0 * (1.0 - m.mse / it->second), 4) + " %";
    }
    std::string mse = ehs::format_g(m.mse, 5);
    if (m.diverged) {
      mse += " (diverged at " + ehs::format_g(m.diverged_at_s, 4) + " s)";
      rc = 1;
    }
    rows.push_back({row_label(c), ctrl, mse, impr, format_g(m.std_x, 4), format_g(m.chattering, 4), format_g(m.effort, 4)});
  }
  std::cout << ehs::markdown_table(
      {"row", "controller", "MSE (m²)", "improvement", "std of x (m)", "chattering (V/s)", "effort (V²)"}, rows);
  return rc;
}

}  // namespace ehs::cli
