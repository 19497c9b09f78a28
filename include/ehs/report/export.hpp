#pragma once
/// \file
/// Exports a fuzzy section as a fuzzylite engine (FLL) or a MATLAB Fuzzy Logic Toolbox system
/// (.fis), both zero-order Sugeno systems that compute exactly what TskCompensator<double> does:
///
/// - inputs `e` (m) and `de` (m/s), terms E1..EN / dE1..dEN: triangles (c_{j-1}, c_j, c_{j+1})
///   inside, the first and last as shoulders that stay at 1 beyond the outermost centres;
/// - output `d` with one `Constant` term per output value (D1..DL for a vector, D<i>_<j> for a
///   grid table), weighted-average defuzzification (fuzzylite `WeightedAverage TakagiSugeno`,
///   MATLAB `wtaver`);
/// - conjunction = the t-norm (fuzzylite `AlgebraicProduct` / `Minimum`, MATLAB `prod` / `min`);
/// - rules: `paired` "if e is E_r and de is dE_r then d is D_r", `grid` every (i, j) in
///   row-major order (a 1-D output vector expanded diagonally, docs/MODEL.md §4);
/// - d = 0 where no rule fires (only possible with `paired` rules: e and e' in sets of
///   different rules).
///
/// .fis (MATLAB Fuzzy Logic Toolbox, Octave fuzzy-logic-toolkit):
/// - input Range = ±10^k, the power of ten at or above 1e9 times the outermost centre: Octave's
///   evalfis refuses inputs outside Range and MATLAB warns, so it holds all the loop can see;
/// - shoulders are trapmf [-DBL_MAX, -R, c_1, c_2] and [c_{N-1}, c_N, R, DBL_MAX] (valid
///   a < b <= c < d): exactly 1 from c_N to the range end R (and, for a client that evaluates
///   outside Range, to ~1e292, where (x - a)/(b - a) stops rounding to >= 1);
/// - paired rules get 2(N-1) catch-all rules with output term `none` = 0 that fire exactly where
///   no tuned rule does: "e is E<k>_or_less and de is dE<k+1>_or_more" and the mirror, whose sets
///   are > 0 exactly on x <= c_k / x >= c_k (trapmf edges one double wide). So evalfis returns
///   ehstune's 0 there instead of failing (Octave) or warning (MATLAB; its output range is
///   symmetric [-M, M] too, so its "no rule fired" mid-range value would be 0 as well).
///   Residual: with the product t-norm, where both memberships are positive but their product
///   underflows (both below ~1e-154, i.e. inputs within 1e-154 set widths of a centre) ehstune
///   sees no rule and the catch-all does not fire either; MATLAB/Octave give 0/0 there.
///
/// FLL (fuzzylite): lock-range off, `Ramp` shoulders (unbounded), `default: 0`,
/// `lock-previous: false`. fuzzylite compares with an absolute tolerance (fl::fuzzylite::macheps,
/// 1e-6 by default, not settable from its command line): memberships within 1e-6 of a vertex snap
/// to it and rules whose activation is <= 1e-6 are dropped. The file is made exact at the default
/// tolerance (see FllScaling): inputs in units of 2^-k m (m/s) in which every set width and
/// non-zero centre is >= 2^36 units, so no input snaps to a vertex but 0 (the doubles next to a
/// vertex >= 2^36 are more than 1e-6 apart), and the power-of-two scaling leaves every membership
/// bit-identical to ehstune's; input terms of height H = 2^480 (product) or 2^900 (min), which
/// multiplies every activation by H^2 or H exactly and leaves the weighted average unchanged.
/// Residual differences, both at inputs a loop cannot meaningfully resolve: (1) within 1e-6
/// scaled units of the centre 0 (1e-6 * 2^-k m, ~4e-22 m for k = 51) the set starting at 0 reads
/// 0 instead of a membership < 2^-54 (the set peaking at 0 reads 1, which its true value rounds
/// to anyway), so a rule that fires only with that membership is dropped: it matters only where
/// it is the only rule firing (paired rules), and then fuzzylite gives 0; (2) a rule whose true
/// activation is below 1e-6/H^2 ~ 1e-295 (product) or 1e-6/H ~ 1e-277 (min) is dropped.

#include <iosfwd>
#include <string>

#include "ehs/config/config.hpp"

namespace ehs {

enum class ExportFormat { fll, fis, c };

/// The C export: STEM.h and STEM.c (ehs_controller, or ehs_compensator_<precision>).
struct CExport {
  std::string header, source;
  std::string stem = "ehs_controller";
};

/// C99 code of the tuned compensator and the complete control law of config `c` (its fuzzy
/// section, controller, nominal model, u_max, sampling and reference), bit-identical to ehstune
/// in double precision (see the generated header for the contract).
CExport export_c(const Config& c, const std::string& name);
/// C99 code of the compensator alone in a reduced precision (float, q31, q15; fuzzy/precision.hpp):
/// ehs_compensator_<p>.h/.c, the code ehstune evaluates with fuzzy.precision = p, with the
/// scalings and the worst-case error against the double compensator (measure_precision_bound)
/// stated in the header. ConfigError when the sets do not fit the format.
CExport export_c_precision(const Config& c, const std::string& name, Precision p);
/// Writes DIR/STEM.h and DIR/STEM.c atomically (creating DIR): export_c for double, else
/// export_c_precision.
void write_c_export(const Config& c, const std::string& dir, const std::string& name, Precision p = Precision::f64);

/// How the FLL is scaled (stated in the file): fuzzylite's inputs are scale_e * e (in units of
/// 2^-exp_e m) and scale_de * e' (2^-exp_de m/s), powers of two that make every set width and
/// non-zero centre at least 2^36 units; every input term has `height` (2^480 with product,
/// 2^900 with min).
struct FllScaling {
  int exp_e = 0, exp_de = 0;
  double scale_e = 1, scale_de = 1;
  double height = 1;
};
/// ConfigError when the scaled spans or outputs would overflow fuzzylite's arithmetic (sets
/// spread over ~30 orders of magnitude: no tuned set is).
FllScaling fll_scaling(const FuzzySpec& f);

/// fuzzylite FLL text.
void export_fll(const FuzzySpec& f, std::ostream& os, const std::string& name = "ehstune");
/// MATLAB .fis text (Fuzzy Logic Toolbox, [System]/[Input1]/[Input2]/[Output1]/[Rules]).
void export_fis(const FuzzySpec& f, std::ostream& os, const std::string& name = "ehstune");

std::string fll_string(const FuzzySpec& f, const std::string& name = "ehstune");
std::string fis_string(const FuzzySpec& f, const std::string& name = "ehstune");
std::string export_string(const FuzzySpec& f, ExportFormat fmt, const std::string& name = "ehstune");

/// "fll" / "fis" / "c" (ConfigError otherwise, naming the option `--format`).
ExportFormat parse_export_format(const std::string& s);

/// Writes the export to `path` atomically (OutputError on failure).
void write_export_file(const FuzzySpec& f, ExportFormat fmt, const std::string& path,
                       const std::string& name = "ehstune");

/// The fuzzy section of a config or tuned-result file (its tuned set), with a display name
/// (the config's name, else the file stem). ConfigError when the file has no fuzzy section.
FuzzySpec load_fuzzy_for_export(const std::string& file, std::string* name = nullptr);

}  // namespace ehs
