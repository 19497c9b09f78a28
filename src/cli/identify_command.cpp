#include "identify_command.hpp"

#include <iostream>
#include <sstream>

#include "ehs/config/config.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/io/input_file.hpp"

namespace ehs::cli {

CLI::App* add_identify_command(CLI::App& app, IdentifyArgs& a) {
  auto* c = app.add_subcommand("identify", "Fit the plant model of a config to measured records (t, u, x [, v, PL, Ps] CSV)");
  c->add_option("config", a.config, "Config (or tuned result) JSON whose plant is the start")->required();
  c->add_option("--data,-d", a.data, "Measured record CSV, repeatable (header t,u,x and optional v,PL,Ps; `simulate --trace` output as is)")->required();
  c->add_option("--validation", a.validation, "Held-out record CSV, repeatable (default: the last --holdout of each --data record)");
  c->add_option("--free", a.free, "Parameters to fit, comma-separated (default kv,Bt,Ctp,beta; see README \"Identification\")");
  c->add_option("--input-hold", a.hold, "How u is held between samples: zoh (zero-order hold) or linear")->capture_default_str();
  c->add_option("--segment-s", a.options.segment_s, "Multiple-shooting segment length, s")->capture_default_str();
  c->add_option("--starts", a.options.starts, "Multi-start: starting points (the config's values first)")->capture_default_str();
  c->add_option("--holdout", a.options.holdout_fraction, "Fraction of each record held out for validation when no --validation file")->capture_default_str();
  c->add_option("--max-iterations", a.options.max_iterations, "Levenberg-Marquardt iterations per solve")->capture_default_str();
  c->add_option("--scenarios", a.options.scenarios, "Write a robust scenarios sample of N configs over estimate ± 2 SE into the fitted config (0: none)")->capture_default_str();
  c->add_option("--seed", a.options.seed, "Seed of that sample")->capture_default_str();
  c->add_option("--threads", a.options.threads, "Threads (starts run in parallel; default: all cores)");
  c->add_option("--out,-o", a.out, "Result JSON: the fitted config plus the identification (default: standard output)");
  c->add_flag("--quiet,-q", a.quiet, "No brief report on standard error");
  return c;
}

int run_identify(IdentifyArgs& a) {
  if (a.hold == "zoh" || a.hold == "zero_order") a.options.hold = InputHold::zero_order;
  else if (a.hold == "linear") a.options.hold = InputHold::linear;
  else throw ConfigError("--input-hold: is \"" + one_line(a.hold.substr(0, 40)) + "\" (expected zoh or linear)");
  if (!a.free.empty()) {
    a.options.free.clear();
    std::stringstream ss(a.free);
    std::string item;
    while (std::getline(ss, item, ',')) a.options.free.push_back(item);
  }
  std::string why;
  if (!a.options.is_valid(&why)) throw ConfigError(why);
  if (!a.out.empty()) check_output_file(a.out, "--out");  // before any work
  const Config base = load_config(a.config);
  std::vector<Record> data, validation;
  for (const auto& f : a.data) data.push_back(read_record(f));
  for (const auto& f : a.validation) validation.push_back(read_record(f));
  const IdentifyResult r = identify(base, data, validation, a.options);
  const std::string doc = to_json(r, a.options).dump(2) + "\n";
  if (a.out.empty()) std::cout << doc;
  else write_file_atomic(a.out, doc);
  if (!a.quiet) std::cerr << r.brief_report() << "\n";
  for (const auto& p : r.parameters)
    if (!p.identifiable && !a.quiet) std::cerr << "ehstune: note: " << p.name << " is not identifiable from these data: " << p.note << "\n";
  return 0;
}

}  // namespace ehs::cli
