#include "ehs/tune/result.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ehs/eval/parameterization.hpp"

namespace ehs {


std::optional<FuzzySpec> rebuild_start_set(const TuneResult& r, const std::string& result_file, std::string* how) {
  namespace fs = std::filesystem;
  Config cfg;
  try {
    cfg = r.parsed_config();
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (!cfg.fuzzy) return std::nullopt;
  auto say = [how](std::string s) {
    if (how) *how = std::move(s);
  };
  // The recorded start values of the free parameters put back into the tuned set.
  std::optional<FuzzySpec> rebuilt;
  try {
    TuningSpec t = cfg.tuning;
    t.min_gap_fraction = 0;  // bounds only matter to the search; keep every tuned value admissible
    t.max_center_e = t.max_center_de = 0;
    t.max_output = 0;
    double dmax = 0;
    for (double d : cfg.fuzzy->outputs) dmax = std::max(dmax, std::fabs(d));
    if (!(dmax > 0)) t.max_output = 1;
    const Parameterization par(*cfg.fuzzy, t, result_file);
    const auto names = par.names();
    if (r.parameters.size() == par.dim()) {
      std::vector<double> x;
      bool ok = true;
      for (std::size_t i = 0; i < par.dim() && ok; ++i) {
        ok = r.parameters[i].name == names[i] && std::isfinite(r.parameters[i].start);
        x.push_back(r.parameters[i].start);
      }
      if (ok) rebuilt = par.to_spec(x);
    }
  } catch (const std::exception&) {
    rebuilt.reset();
  }
  // Prefer the config file the tuning started from, when it still holds that start.
  if (!r.config_file.empty()) {
    const fs::path cf = r.config_file;
    std::vector<fs::path> cands{cf};
    if (!cf.is_absolute() && !result_file.empty())
      for (fs::path d = fs::absolute(result_file).parent_path(); !d.empty(); d = d.parent_path()) {
        cands.push_back(d / cf);
        if (d == d.root_path()) break;
      }
    for (const auto& p : cands) {
      std::error_code ec;
      if (!fs::is_regular_file(p, ec)) continue;
      try {
        const Config c = load_config(p.string());
        if (!c.fuzzy) continue;
        if (rebuilt && !same_set(*rebuilt, *c.fuzzy, 1e-9)) continue;
        if (!rebuilt &&
            !(c.fuzzy->rules == cfg.fuzzy->rules && c.fuzzy->centers_e.size() == cfg.fuzzy->centers_e.size()))
          continue;
        say("its config file `" + r.config_file + "`");
        return c.fuzzy;
      } catch (const std::exception&) {
        continue;
      }
    }
  }
  if (rebuilt) say("rebuilt from the recorded start parameters");
  return rebuilt;
}

}  // namespace ehs
