#include "ehs/report/report.hpp"

#include <cctype>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "ehs/io/atomic_file.hpp"
#include "ehs/report/gnuplot.hpp"
#include "ehs/tune/summary.hpp"
#include "plot.hpp"
#include "report_inputs.hpp"

namespace ehs {

namespace {

namespace fs = std::filesystem;

std::string sanitize(const std::string& s) {
  std::string r;
  for (char ch : s) r += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_') ? ch : '_';
  return r.empty() ? "input" : r;
}

constexpr const char* kSensitivityText =
    "kv sensitivity (spread): the tuned compensator re-simulated with the valve gain kv changed by 8 relative "
    "amounts between -1e-9 and +1e-9 (far below any real tolerance); spread = (largest - smallest of those 8 MSEs) "
    "/ the MSE at the nominal kv. A smooth closed loop moves by about 1e-9 (shown as ~0 %); a spread of several % "
    "means the tuned point sits in a chaotic region of the loop (docs/MODEL.md section 8): its exact MSE is not "
    "reproducible on a real plant, though its level may be.";

}  // namespace

void write_report(const std::vector<std::string>& files, const std::string& out_dir, const ReportOptions& opt) {
  using namespace report;
  if (files.empty()) throw ConfigError("report: no inputs (expected tuned-result or config JSON files)");
  if (report::find_program("gnuplot").empty())
    throw std::runtime_error("gnuplot: not found in PATH (expected gnuplot to render the report's plots; "
                             "install the Debian package gnuplot-nox)");
  std::vector<Input> inputs;
  std::set<std::string> labels;
  for (const auto& f : files) {
    Input in = load_input(f);
    std::string base = sanitize(fs::path(f).stem().string()), label = base;
    for (int k = 2; labels.count(label); ++k) label = base + "-" + std::to_string(k);
    labels.insert(label);
    in.label = label;
    build_variants(in);
    inputs.push_back(std::move(in));
  }
  for (auto& in : inputs) simulate_all(in);

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir))
    throw OutputError(out_dir + ": cannot create the report folder" + (ec ? ": " + ec.message() : std::string()));

  // Plots.
  std::vector<Plot> plots;
  std::map<std::string, std::vector<std::size_t>> per_input;
  for (const auto& in : inputs) {
    auto add = [&](Plot p) {
      per_input[in.label].push_back(plots.size());
      plots.push_back(std::move(p));
    };
    if (in.identified)
      for (Plot& p : identification_plots(in)) add(std::move(p));
    add(tracking_plot(in));
    add(error_plot(in));
    add(control_plot(in));
    add(phase_plot(in));
    if (in.cfg.fuzzy || in.cfg.reference) add(membership_plot(in));
  }
  std::optional<std::size_t> convergence, switching, tradeoff;
  if (Plot t = tradeoff_plot(inputs); !t.body.empty()) {
    tradeoff = plots.size();
    plots.push_back(std::move(t));
  }
  if (Plot c = convergence_plot(inputs); !c.body.empty()) {
    convergence = plots.size();
    plots.push_back(std::move(c));
  }
  {
    const Variant *sign = nullptr, *sat = nullptr;
    std::string sign_src, sat_src;
    for (const auto& in : inputs)
      for (const auto& v : in.v) {
        const Family f = family_of(v.cfg);
        // Prefer the plain controllers (no compensation) of each switching law, plain configs first.
        auto rank = [](const Variant* x) { return !x ? 9 : (x->cfg.fuzzy ? 2 : 0) + (x->key == "config" ? 0 : 1); };
        auto better = [&](const Variant* cur) { return rank(&v) < rank(cur); };
        const std::string src = v.key == "config" ? in.label : in.label + ": " + v.key;
        if (f == Family::sm_sign && better(sign)) sign = &v, sign_src = src;
        if (f == Family::sm_sat && better(sat)) sat = &v, sat_src = src;
      }
    if (sign && sat) {
      switching = plots.size();
      plots.push_back(switching_plot(*sign, sign_src, *sat, sat_src));
    }
  }
  for (const auto& p : plots) write_file_atomic((fs::path(out_dir) / (p.name + ".dat")).string(), p.data);
  write_file_atomic((fs::path(out_dir) / "report.gp").string(), gnuplot_script(plots, opt.svg));
  for (const auto& p : plots)
    for (const char* ext : {".png", ".svg"}) fs::remove(fs::path(out_dir) / (p.name + ext), ec);
  report::run_gnuplot(out_dir, "report.gp");
  if (!opt.gnuplot) {  // the sources were only needed to render
    for (const auto& p : plots) fs::remove(fs::path(out_dir) / (p.name + ".dat"), ec);
    fs::remove(fs::path(out_dir) / "report.gp", ec);
  }
  const std::string svg_ext = opt.svg ? ".svg" : ".png";
  for (const auto& p : plots)
    for (const std::string& ext : {std::string(".png"), svg_ext}) {
      const fs::path f = fs::path(out_dir) / (p.name + ext);
      if (!fs::is_regular_file(f) || fs::file_size(f) == 0)
        throw std::runtime_error("gnuplot: did not render " + f.string());
    }

  // Document.
  Document doc;
  doc.heading(1, "ehstune report");
  doc.paragraph("Tuned results and configs of the electro-hydraulic servo loop compared with the study \"Analysis of "
                "fuzzy compensation applied on the control of electro-hydraulic servo systems\" (docs/MODEL.md). "
                "Tables come from the result files; plots from re-simulating each config (ehstune " EHS_VERSION ").");
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& in : inputs) {
      std::string method = "–", evals = "–", wall = "–", complete = "–";
      if (in.tuned) {
        method = in.result->method;
        evals = std::to_string(in.result->evaluations);
        wall = fmtg(in.result->wall_time_s, 3);
        complete = in.result->complete ? "yes" : "no (interrupted)";
      }
      rows.push_back({in.label, "`" + in.file + "`", in.name, inputs_kind(in), method, evals, wall, complete});
    }
    doc.table({"label", "file", "name", "kind", "method", "evaluations", "wall time (s)", "complete"}, rows);
  }

  if (tradeoff) {
    doc.heading(2, "MSE against chattering");
    const Plot& p = plots[*tradeoff];
    doc.figure(p.name + ".png", opt.svg ? p.name + ".svg" : "", p.caption);
  }

  doc.heading(2, "Table 1: the study and ehstune");
  doc.paragraph("The study's columns are its own numbers as printed (docs/MODEL.md §6); its SM rows are compared with "
                "ehstune's boundary-layer SM (sat). ehstune's columns are read from the result files: for a tuned "
                "result its uncompensated controller, its start (the equal sets), its reference (the heuristic "
                "sets) and its tuned compensator; a plain config is simulated. Improvement is 1 - MSE/MSE of the "
                "uncompensated controller of the same result (for configs: of the uncompensated config of the same "
                "controller among the inputs). MSE in m², std of x in m (population), chattering = mean |Δsat(u)| "
                "per second (V/s), effort = mean sat(u)² (V²). Results with scenarios show means over their "
                "training scenarios and, where held-out scenarios exist, train / validation MSE.");
  {
    report::Block t = table1(inputs);
    doc.table(t.header, t.rows);
  }

  std::vector<ResultRow> rr;
  for (const auto& in : inputs)
    if (in.tuned) rr.push_back({in.label, *in.result});
  if (!rr.empty()) {
    doc.heading(2, "Tuned results");
    doc.paragraph("One row per tuned result (what each one optimised is stated in its own section below). "
                  "tuned/heuristic = MSE tuned / MSE of the study's heuristic sets; better than start = 1 - MSE "
                  "tuned / MSE start. " + std::string(kSensitivityText));
    doc.markdown_table(results_table(rr));
  }
  if (convergence) {
    doc.heading(2, "Convergence");
    const Plot& p = plots[*convergence];
    doc.figure(p.name + ".png", opt.svg ? p.name + ".svg" : "", p.caption);
  }
  if (switching) {
    doc.heading(2, "Sliding mode: sign against sat");
    const Plot& p = plots[*switching];
    doc.figure(p.name + ".png", opt.svg ? p.name + ".svg" : "", p.caption);
  }
  for (const auto& in : inputs) {
    doc.heading(2, in.label + ": " + in.name);
    std::string intro = "`" + in.file + "`: " + inputs_kind(in) + ".";
    if (in.tuned) {
      const TuneResult& r = *in.result;
      std::string stop = r.stop_reason;
      while (!stop.empty() && (stop.back() == '.' || stop.back() == ' ')) stop.pop_back();
      intro += " Method " + r.method + ", seed " + std::to_string(r.seed) + ", " + std::to_string(r.starts) +
               " start(s), " + std::to_string(r.evaluations) + " evaluations, stop reason: " + stop + ".";
      if (!in.start_source.empty()) intro += " Start set: " + in.start_source + ".";
    }
    doc.paragraph(intro);
    if (in.identified) identification_section(doc, in);
    if (in.tuned) optimisation_section(doc, in);
    sets_table(doc, in);
    for (const auto& n : in.notes) doc.paragraph(n);
    for (std::size_t i : per_input[in.label]) {
      const Plot& p = plots[i];
      doc.figure(p.name + ".png", opt.svg ? p.name + ".svg" : "", p.caption);
    }
  }
  doc.heading(2, "Files");
  doc.paragraph(std::string("Every plot is a PNG rendered by gnuplot") +
                (opt.svg ? ", with an SVG of it next to it" : "") +
                (opt.gnuplot ? ", from `report.gp` and the `.dat` files in this folder (`gnuplot report.gp` "
                               "re-renders them)"
                             : "") +
                ". Plot data are reduced to what the figures resolve: time series as the minimum and maximum of each "
                "of 800 time buckets (about one per pixel column), phase-plane paths snapped to a 320 × 320 grid "
                "per panel (under a pixel). report.md and report.html hold the same content; the HTML page has the "
                "images inline." +
                (opt.svg && opt.gnuplot ? ""
                                        : " `ehstune report --svg` adds SVG plots, `--gnuplot` keeps the gnuplot "
                                          "script and data."));

  write_file_atomic((fs::path(out_dir) / "report.md").string(), doc.markdown());
  write_file_atomic((fs::path(out_dir) / "report.html").string(), doc.html("ehstune report", out_dir));
}

}  // namespace ehs
