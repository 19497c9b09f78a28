#include <algorithm>
#include <cmath>

#include "ehs/report/report.hpp"
#include "report_inputs.hpp"

namespace ehs {

const std::vector<StudyRow>& study_table1() {
  static const std::vector<StudyRow> rows = {
      {"FL", "0.0971", "–", "0.3065"},
      {"FL + fuzzy, equal", "0.0730", "24.82 %", "0.3413"},
      {"FL + fuzzy, heuristic", "0.0022", "97.73 %", "0.3539"},
      {"SM", "0.0029", "–", "0.3535"},
      {"SM + fuzzy, equal", "0.0018", "38 %", "0.3541"},
  };
  return rows;
}

namespace report {

Numbers numbers_of(const Input& in, const Variant& v, const std::vector<Input>& all) {
  Numbers n;
  if (in.tuned) {
    const TuneResult& r = *in.result;
    if (const PointResult* p = stored_point(r, v.doc_key)) {
      n.mse = p->metrics.mse;
      n.std_x = p->metrics.std_x;
      n.chat = p->metrics.chattering;
      n.effort = p->metrics.effort;
    }
    const double base = stored_mse(r, "uncompensated");
    if (v.key != "uncompensated" && base > 0) n.impr = 1.0 - n.mse / base;
    if (const PointResult* p = stored_point(r, v.doc_key, true)) {
      n.train = n.mse;
      n.val = p->metrics.mse;
    }
    return n;
  }
  n.mse = v.sim.mse;
  n.std_x = v.sim.std_x;
  n.chat = v.sim.chattering;
  n.effort = v.sim.effort;
  if (in.cfg.fuzzy) {
    for (const auto& o : all)
      if (!o.tuned && !o.cfg.fuzzy && family_of(o.cfg) == family_of(in.cfg) && o.v.front().sim.mse > 0) {
        n.impr = 1.0 - n.mse / o.v.front().sim.mse;
        break;
      }
  }
  return n;
}

struct TableRow {
  int family = 0, kind = 0, order = 0;
  int study = -1;
  std::string row, sources;
  std::vector<std::string> cells;  // mse, improvement, std_x, chattering, effort, train/validation
};

std::vector<std::string> cells_of(const Numbers& n) {
  std::string tv = "–";
  if (std::isfinite(n.train) || std::isfinite(n.val)) tv = fmt_mse(n.train) + " / " + fmt_mse(n.val);
  return {fmt_mse(n.mse), fmt_pct(n.impr), fmt_val(n.std_x), fmt_val(n.chat), fmt_val(n.effort), tv};
}

std::string set_suffix(const FuzzySpec& f) {
  std::string s = " + fuzzy";
  if (f.rules == RuleBase::grid) s += " grid";
  if (f.tnorm == TNorm::min) s += " (min)";
  return s;
}

report::Block table1(const std::vector<Input>& inputs) {
  std::vector<TableRow> rows;
  int order = 0;
  for (const auto& in : inputs) {
    for (const auto& v : in.v) {
      TableRow r;
      const Family fam = family_of(v.cfg);
      r.family = static_cast<int>(fam);
      const FuzzySpec* f = v.cfg.fuzzy ? &*v.cfg.fuzzy : nullptr;
      const SetKind k = classify(v.cfg, f);
      const bool plain_set = f && f->rules == RuleBase::paired && f->tnorm == TNorm::product;
      const bool nominal = v.cfg.scenarios_json.is_null();
      r.row = family_name(fam);
      if (v.key == "tuned") {
        r.kind = 4;
        r.row += set_suffix(*f) + ", tuned (" + in.result->method + ")";
      } else if (!f) {
        r.kind = 0;
        if (nominal && fam == Family::fl) r.study = 0;
        if (nominal && fam == Family::sm_sat) r.study = 3;
      } else if (k == SetKind::equal) {
        r.kind = 1;
        r.row += set_suffix(*f) + ", equal";
        if (nominal && plain_set && fam == Family::fl) r.study = 1;
        if (nominal && plain_set && fam == Family::sm_sat) r.study = 4;
      } else if (k == SetKind::heuristic) {
        r.kind = 2;
        r.row += set_suffix(*f) + ", heuristic";
        if (nominal && plain_set && fam == Family::fl) r.study = 2;
      } else {
        r.kind = 3;
        r.row += set_suffix(*f) + (v.key == "start" ? ", start" : ", other sets");
      }
      if (!nominal)
        r.row += " [" + std::to_string(v.cfg.train.size()) + " training scenario" + (v.cfg.train.size() == 1 ? "]" : "s]");
      r.sources = in.label + ": " + v.key;
      r.cells = cells_of(numbers_of(in, v, inputs));
      r.order = order++;
      // Identical rows (the same config in several results) are listed once.
      bool merged = false;
      for (auto& o : rows)
        if (o.row == r.row && o.cells == r.cells && o.study == r.study) {
          o.sources += ", " + r.sources;
          merged = true;
          break;
        }
      if (!merged) rows.push_back(r);
    }
  }
  // Study rows no input matched still show the study's numbers.
  const int study_family[] = {0, 0, 0, 1, 1}, study_kind[] = {0, 1, 2, 0, 1};
  const char* study_rows[] = {"FL", "FL + fuzzy, equal", "FL + fuzzy, heuristic", "SM (sat)", "SM (sat) + fuzzy, equal"};
  for (int s = 0; s < 5; ++s) {
    bool found = false;
    for (const auto& r : rows) found |= r.study == s;
    if (!found) {
      TableRow r;
      r.family = study_family[s];
      r.kind = study_kind[s];
      r.study = s;
      r.row = study_rows[s];
      r.sources = "–";
      r.cells = {"–", "–", "–", "–", "–", "–"};
      r.order = -1;
      rows.push_back(r);
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const TableRow& a, const TableRow& b) {
    if (a.family != b.family) return a.family < b.family;
    if (a.kind != b.kind) return a.kind < b.kind;
    if ((a.study < 0) != (b.study < 0)) return a.study >= 0;
    return a.order < b.order;
  });
  report::Block b{report::Block::Kind::table, 0, {}, {}, {}, {}, {}};
  b.header = {"row", "ehstune source", "MSE study (m²)", "MSE ehstune (m²)", "improvement study",
              "improvement ehstune", "std of x study (m)", "std of x ehstune (m)", "chattering (V/s)",
              "effort (V²)", "MSE train / validation (m²)"};
  for (const auto& r : rows) {
    const StudyRow* s = r.study >= 0 ? &study_table1()[r.study] : nullptr;
    b.rows.push_back({r.row, r.sources, s ? s->mse : "–", r.cells[0], s ? s->improvement : "–", r.cells[1],
                      s ? s->std_x : "–", r.cells[2], r.cells[3], r.cells[4], r.cells[5]});
  }
  return b;
}

}  // namespace report
}  // namespace ehs
