// C99 code of the compensator for controllers without a double-precision FPU
// (`ehstune export --format c --precision float|q31|q15`): the code ehstune itself evaluates
// with fuzzy.precision (include/ehs/fuzzy/precision.hpp, src/fuzzy/precision.cpp), written
// operation for operation, with the scalings and the measured worst-case error in the header.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "ehs/config/enum_names.hpp"
#include "c_activation.hpp"
#include "ehs/core/format.hpp"
#include "ehs/io/atomic_file.hpp"
#include "ehs/report/export.hpp"

namespace ehs {

namespace {

std::string g(double v, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

/// Exact C literal of a float (hex float, f suffix) with its decimal value as a comment.
std::string hex_f(float v) {
  char buf[128];
  if (v == 0) return std::signbit(v) ? "-0.0f" : "0.0f";
  std::snprintf(buf, sizeof buf, "%af /* %.9g */", static_cast<double>(v), static_cast<double>(v));
  return buf;
}

template <class T>
std::string table_f(const char* name, const std::vector<T>& v) {
  std::ostringstream os;
  os << "static const float " << name << "[" << v.size() << "] = {\n";
  for (std::size_t i = 0; i < v.size(); ++i) os << "    " << hex_f(v[i]) << (i + 1 < v.size() ? ",\n" : "\n");
  os << "};\n";
  return os.str();
}

template <class Data>
std::string int_literal(Data q) {
  if (q == std::numeric_limits<Data>::min()) return "(" + std::to_string(static_cast<long long>(q) + 1) + " - 1)";
  return std::to_string(static_cast<long long>(q));
}

template <class Data>
std::string table_q(const char* type, const char* name, const std::vector<Data>& v, int frac, const char* unit) {
  std::ostringstream os;
  os << "static const " << type << " " << name << "[" << v.size() << "] = {\n";
  for (std::size_t i = 0; i < v.size(); ++i)
    os << "    " << int_literal(v[i]) << (i + 1 < v.size() ? "," : "") << " /* "
       << g(std::ldexp(static_cast<double>(v[i]), -frac), 9) << " " << unit << " */\n";
  os << "};\n";
  return os.str();
}

/// The header's statement of the bound (shared by the three variants).
std::string bound_text(const PrecisionBound& b, bool paired, const char* unit, const std::string& step_note) {
  std::ostringstream h;
  const double band_pct = b.points ? 100.0 * static_cast<double>(b.band_points) / static_cast<double>(b.points) : 0.0;
  h << " * Worst-case error against ehstune's double compensator (max |D_r| = " << g(b.max_abs_output, 6) << " " << unit
    << "), by the total\n"
    << " * firing strength W = sum w_r at the input (the smaller of the double's and this code's):\n";
  const char* names[] = {"EHS_ERROR_BOUND", "EHS_ERROR_BOUND_W64", "EHS_ERROR_BOUND_W16", "EHS_ERROR_BOUND_W4"};
  for (std::size_t i = 0; i < b.tiers.size() && i < 4; ++i) {
    const PrecisionTier& t = b.tiers[i];
    h << " *   W >= " << (i == 0 ? g(t.min_strength, 4) + (paired ? " (all but the jump band)" : "") : "1/" + g(1.0 / t.min_strength, 3))
      << ": |d - d_double| <= " << g(t.bound, 4) << " " << unit << " (" << names[i] << "; largest seen " << g(t.measured, 4)
      << " at e = " << g(t.worst_e, 9) << ", e' = " << g(t.worst_de, 9) << ")\n";
  }
  h << " * " << (paired ? "Paired rules: W >= 1/4 except near the corners of the cells where one or two rules fire\n"
                        " * weakly; there d is a ratio of two small weights and moves by a whole D_r within a few\n"
                        " * input steps, so the error grows like step / (W * set width).\n"
                      : "Grid rules: W >= 1 everywhere (the tiers agree).\n")
    << " * How it was obtained: ehstune evaluated this code and the double compensator at export on " << b.points
    << "\n"
    << " * points: every centre and 1/2..64 input steps either side of it, fractions 1e-3..1-1e-3 of\n"
    << " * every segment, a 65-point grid over the outer centres +-10 % of the span (all combinations),\n"
    << " * 2e5 uniform points and 1e5 within 16 steps of a centre line. Each stated bound is twice the\n"
    << " * larger of the largest error seen and max(error*W)/W_min (the 1/W growth extrapolated to the\n"
    << " * tier's threshold W_min), plus one output step (" << g(b.output_step, 4) << " " << unit
    << "). Why sampling finds the worst case: the error is the\n"
    << " * input rounding (" << step_note << ") times the local slope of d, plus the\n"
    << " * rounding of memberships, weights and the final division; the slope is largest in the\n"
    << " * narrowest sets, next to their centres, which the sample covers at every step offset; the\n"
    << " * factor 2 covers the points between samples.\n"
    << " * It is measured, not proven: tests/precision_test.cpp checks it again on >= 10^5 other points.\n"
    << " * Inputs beyond the outer centres: the compensator is constant there in that input, so the\n"
    << " * bound over the sampled box holds for every finite input.\n";
  if (paired)
    h << " * Jump band (paired rules only): where no rule fires the double compensator returns 0, and\n"
      << " * at the edge of such a region it jumps from D_r to 0 while its total firing strength\n"
      << " * W = sum w_r tends to 0. No finite precision follows that: the band is the set where\n"
      << " * 0 < W < " << g(b.tau, 4) << " for the double compensator or for this code. There this code returns a\n"
      << " * weighted mean of the outputs of the rules it fires, or 0 (|d| <= max |D_r|; largest seen\n"
      << " * " << g(b.band_max_abs, 4) << "). " << b.band_points << " of the " << b.points << " points (" << g(band_pct, 3)
      << " %; they crowd the centre lines) lay in it,\n"
      << " * " << g(100.0 * b.band_area, 3) << " % of the uniform ones (its share of the input box).\n";
  else
    h << " * Grid rules: every input fires rules of total strength >= 1, so there is no jump band.\n";
  return h.str();
}

std::string bound_defines(const PrecisionBound& b, const char* unit) {
  std::ostringstream h;
  const char* names[] = {"EHS_ERROR_BOUND", "EHS_ERROR_BOUND_W64", "EHS_ERROR_BOUND_W16", "EHS_ERROR_BOUND_W4"};
  h << "/** Worst-case |d - d_double|, " << unit << ": outside the jump band, and where W >= 1/64, 1/16, 1/4 (see above). */\n";
  for (std::size_t i = 0; i < b.tiers.size() && i < 4; ++i) h << "#define " << names[i] << " (" << g(b.tiers[i].bound, 17) << ")\n";
  h << "\n";
  return h.str();
}


/// The activation of the Q formats; @W@ is the wide type.
const char* kActivateQ = R"(typedef struct {
  int lo, count;
  @W@ mu_lo, mu_hi;
} ehs_activation;

/* The (at most two) active sets of one input: lo and lo + 1 with memberships mu_lo, mu_hi in
 * units of 1/EHS_ONE, mu_hi = round((x - c_lo)*EHS_ONE/(c_hi - c_lo)), mu_lo = EHS_ONE - mu_hi. */
static ehs_activation ehs_activate(const @D@ *c, int n, @D@ x) {
  ehs_activation a;
  int lo = 0, hi = n - 1;
  @W@ width, off;
  a.lo = 0;
  a.count = 1;
  a.mu_lo = EHS_ONE;
  a.mu_hi = 0;
  if (n == 1 || !(x > c[0])) return a; /* left shoulder */
  if (x >= c[n - 1]) {
    a.lo = n - 1;
    return a; /* right shoulder */
  }
  while (hi - lo > 1) { /* c[lo] <= x < c[hi] */
    const int mid = lo + (hi - lo) / 2;
    if (x < c[mid])
      hi = mid;
    else
      lo = mid;
  }
  width = (@W@)c[hi] - (@W@)c[hi - 1];
  off = (@W@)x - (@W@)c[hi - 1];
  a.lo = hi - 1;
  a.mu_hi = (off * EHS_ONE + width / 2) / width;
  a.mu_lo = EHS_ONE - a.mu_hi;
  a.count = (a.mu_hi > 0) ? 2 : 1;
  return a;
}

)";

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

/// The rule loop (shared): `T` the accumulator type, `w_expr` the weight.
std::string rule_loop(const char* T, bool paired, const std::string& w_expr, const std::string& term) {
  std::ostringstream s;
  s << "  for (i = 0; i < ae.count; ++i) {\n"
    << "    const int ie = ae.lo + i;\n"
    << "    const " << T << " me = (i == 0) ? ae.mu_lo : ae.mu_hi;\n"
    << "    for (j = 0; j < ad.count; ++j) {\n"
    << "      const int jd = ad.lo + j;\n"
    << "      const " << T << " md = (j == 0) ? ad.mu_lo : ad.mu_hi;\n"
    << "      " << T << " w;\n";
  if (paired) s << "      if (ie != jd) continue;\n";
  s << "      w = " << w_expr << ";\n"
    << "      num += " << term << ";\n"
    << "      den += w;\n"
    << "    }\n  }\n";
  return s.str();
}

struct Names {
  std::string guard, stem, fn;
};

std::string header_open(const Names& n, const std::string& name, const FuzzySpec& f, const std::string& what) {
  std::ostringstream h;
  h << "/* " << n.stem << ".h: the tuned fuzzy compensator of \"" << name << "\" in " << what << ",\n"
    << " * generated by ehstune " << EHS_VERSION << " (`ehstune export ... --format c --precision "
    << name_of(f.precision) << "`).\n"
    << " * C99, no heap, no mutable globals, reentrant: every table is static const and the function\n"
    << " * keeps no state.\n"
    << " *\n"
    << " * Compensator (docs/MODEL.md section 4): " << name_of(f.rules) << " rules, t-norm " << name_of(f.tnorm) << ", "
    << f.centers_e.size() << " x " << f.centers_de.size() << " sets;\n"
    << " *   d = sum(w_r*D_r)/sum(w_r), d = 0 where no rule fires.\n";
  return h.str();
}

}  // namespace

CExport export_c_precision(const Config& c, const std::string& name, Precision p) {
  if (!c.fuzzy) throw ConfigError(c.file + ": /fuzzy: is null (expected a fuzzy section to export)");
  FuzzySpec f = *c.fuzzy;
  f.precision = p;
  const TskCompensator<double> ref = f.make();
  CompensatorVariant v;
  try {
    v = make_variant(ref, p);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(c.file + ": /fuzzy: does not fit --precision " + precision_name(p) + ": " + e.what());
  }
  const PrecisionBound b = measure_precision_bound(ref, v);
  const bool paired = f.rules == RuleBase::paired, prod = f.tnorm == TNorm::product;
  const bool fl = c.spec.controller.type == ControllerType::fl;
  const char* unit = fl ? "V" : "m/s^3";
  const std::string P = precision_name(p);
  Names n{"EHS_COMPENSATOR_" + std::string(p == Precision::f32 ? "FLOAT" : (p == Precision::q31 ? "Q31" : "Q15")) + "_H",
          "ehs_compensator_" + P, "ehs_compensator_" + P};
  CExport x;
  x.stem = n.stem;
  std::ostringstream h, src;
  const std::string term = paired ? "ehs_out[ie]" : "ehs_out[ie * EHS_NDE + jd]";

  if (const auto* fv = std::get_if<FloatTsk>(&v)) {
    const TskCompensator<float>& t = fv->tsk();
    h << header_open(n, name, f, "IEEE single precision")
      << " *\n"
      << " * The double algorithm in float, operation for operation: centres and outputs rounded to\n"
      << " * float, e and e' (m, m/s) converted by the caller (a double e: (float)e, round to nearest).\n"
      << " * Needs float operations evaluated in float (FLT_EVAL_METHOD == 0: SSE, ARMv7-M FPv4-SP,\n"
      << " * RISC-V F; the source refuses to compile otherwise) and no FMA contraction\n"
      << " * (-ffp-contract=off; no -ffast-math). ehstune evaluates exactly this code when\n"
      << " * fuzzy.precision = \"float\" (`ehstune simulate`): (double)" << n.fn << "((float)e, (float)de)\n"
      << " * is bit for bit what its simulator uses (tests/precision_test.cpp).\n"
      << " *\n"
      << bound_text(b, paired, unit, "float rounding, 2^-24 relative") << " */\n"
      << "#ifndef " << n.guard << "\n#define " << n.guard << "\n\n"
      << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
      << bound_defines(b, unit)
      << "/** The tuned compensator d = f(e, e'), e in m, e' in m/s, d in " << unit << ". */\n"
      << "float " << n.fn << "(float e, float de);\n\n"
      << "#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << n.guard << " */\n";
    src << "/* " << n.stem << ".c: generated by ehstune " << EHS_VERSION << " for \"" << name << "\" (see " << n.stem
        << ".h). */\n"
        << "#include \"" << n.stem << ".h\"\n\n#include <float.h>\n\n"
        << "#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0\n"
        << "#error \"" << n.stem << ".c needs float operations evaluated in float (FLT_EVAL_METHOD == 0)\"\n#endif\n\n"
        << "#define EHS_NE " << t.centers_e().size() << "\n#define EHS_NDE " << t.centers_de().size() << "\n\n"
        << table_f("ehs_ce", t.centers_e()) << table_f("ehs_cde", t.centers_de())
        << (paired ? "/* D_r, one per rule */\n" : "/* D[i][j], row-major, row i over the sets of e */\n")
        << table_f("ehs_out", t.outputs()) << "\n"
        << c_text::activation("float", "1.0f", "0.0f") << "float " << n.fn << "(float e, float de) {\n"
        << "  const ehs_activation ae = ehs_activate(ehs_ce, EHS_NE, e);\n"
        << "  const ehs_activation ad = ehs_activate(ehs_cde, EHS_NDE, de);\n"
        << "  float num = 0.0f, den = 0.0f;\n  int i, j;\n"
        << rule_loop("float", paired, prod ? "me * md" : "(me <= md) ? me : md", "w * " + term)
        << "  if (!(den > 0.0f)) return 0.0f;\n  return num / den;\n}\n";
    x.header = h.str();
    x.source = src.str();
    return x;
  }

  // Q formats.
  const bool q31 = p == Precision::q31;
  const char* D = q31 ? "int32_t" : "int16_t";
  const char* W = q31 ? "int64_t" : "int32_t";
  const int bits = q31 ? 32 : 16, mu_bits = q31 ? Q31Format::kMuBits : Q15Format::kMuBits;
  const long long qmax = q31 ? 2147483647LL : 32767LL;
  const std::string Pu = q31 ? "Q31" : "Q15";
  int fe = 0, fde = 0, fd = 0;
  std::string tables;
  auto fill = [&](const auto& q) {
    fe = q.frac_e();
    fde = q.frac_de();
    fd = q.frac_d();
    tables = table_q(D, "ehs_ce", q.centers_e(), fe, "m") + table_q(D, "ehs_cde", q.centers_de(), fde, "m/s") +
             (paired ? "/* D_r, one per rule */\n" : "/* D[i][j], row-major, row i over the sets of e */\n") +
             table_q(D, "ehs_out", q.outputs(), fd, unit);
  };
  if (q31) fill(std::get<Q31Tsk>(v));
  else fill(std::get<Q15Tsk>(v));
  auto range = [&](int frac, const char* u) {
    return "step 2^" + std::to_string(-frac) + " = " + g(std::ldexp(1.0, -frac), 4) + " " + u + ", representable [" +
           g(std::ldexp(static_cast<double>(-qmax - 1), -frac), 6) + ", " + g(std::ldexp(static_cast<double>(qmax), -frac), 6) +
           "] " + u;
  };
  const std::string pre = "EHS_" + Pu + "_";
  h << header_open(n, name, f, Pu + " fixed point")
    << " *\n"
    << " * Integer arithmetic only: " << D << " data, " << W << " intermediates (every intermediate fits;\n"
    << " * bounds in ehstune's src/fuzzy/precision.cpp), saturating, no floating point.\n"
    << " * Scalings, powers of two chosen from the tuned sets (the largest that hold every centre of\n"
    << " * the input, every rule output):\n"
    << " *   e  = e_q  * 2^-" << pre << "FRAC_E  m,   FRAC_E  = " << fe << ": " << range(fe, "m") << "\n"
    << " *   e' = de_q * 2^-" << pre << "FRAC_DE m/s, FRAC_DE = " << fde << ": " << range(fde, "m/s") << "\n"
    << " *   d  = d_q  * 2^-" << pre << "FRAC_D  " << unit << ", FRAC_D = " << fd << ": " << range(fd, unit) << "\n"
    << " * Inputs beyond the representable range saturate (ehs_" << P << "_from_real does): that is exact, the\n"
    << " * compensator is constant beyond its outer centres (e: " << g(f.centers_e.front(), 6) << " .. "
    << g(f.centers_e.back(), 6) << " m, e': " << g(f.centers_de.front(), 6) << " .. " << g(f.centers_de.back(), 6)
    << " m/s).\n"
    << " * Arithmetic (ONE = 2^" << mu_bits << ", round = half away from zero):\n"
    << " *   mu_hi = round((x - c_lo)*ONE/(c_hi - c_lo)), mu_lo = ONE - mu_hi\n"
    << " *   w = " << (prod ? "round(mu_e*mu_de/ONE)" : "min(mu_e, mu_de)") << ", d_q = round(sum w*D_q / sum w) (0 where sum w = 0)\n"
    << " * From a real value (host side, needs double): q = saturate(floor(v*2^frac + 0.5)), NaN -> 0\n"
    << " * (ehs_" << P << "_from_real). ehstune evaluates exactly this code when fuzzy.precision = \"" << P << "\"\n"
    << " * (`ehstune simulate`): ehs_" << P << "_to_real(" << n.fn << "(ehs_" << P << "_from_real(e, FRAC_E),\n"
    << " * ehs_" << P << "_from_real(de, FRAC_DE)), FRAC_D) is bit for bit what its simulator uses\n"
    << " * (tests/precision_test.cpp).\n"
    << " *\n"
    << bound_text(b, paired, unit, "half a step of e and of e'") << " */\n"
    << "#ifndef " << n.guard << "\n#define " << n.guard << "\n\n#include <stdint.h>\n\n"
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
    << "#define " << pre << "FRAC_E " << fe << "   /**< e = e_q * 2^-FRAC_E m */\n"
    << "#define " << pre << "FRAC_DE " << fde << "  /**< e' = de_q * 2^-FRAC_DE m/s */\n"
    << "#define " << pre << "FRAC_D " << fd << "   /**< d = d_q * 2^-FRAC_D " << unit << " */\n"
    << bound_defines(b, unit)
    << "/** The tuned compensator d_q = f(e_q, e'_q) in the scalings above. */\n"
    << D << " " << n.fn << "(" << D << " e_q, " << D << " de_q);\n\n"
    << "/** Host-side conversions (double; not needed by the compensator): saturate(floor(v*2^frac + 0.5)),\n"
    << " * NaN -> 0, and q*2^-frac. */\n"
    << D << " ehs_" << P << "_from_real(double v, int frac);\n"
    << "double ehs_" << P << "_to_real(" << D << " q, int frac);\n\n"
    << "#ifdef __cplusplus\n}\n#endif\n\n#endif /* " << n.guard << " */\n";
  const std::string w_expr = prod ? std::string("(me * md + EHS_ONE / 2) >> ") + std::to_string(mu_bits) : "(me <= md) ? me : md";
  src << "/* " << n.stem << ".c: generated by ehstune " << EHS_VERSION << " for \"" << name << "\" (see " << n.stem
      << ".h). */\n"
      << "#include \"" << n.stem << ".h\"\n\n#include <math.h>\n\n"
      << "#define EHS_NE " << f.centers_e.size() << "\n#define EHS_NDE " << f.centers_de.size() << "\n"
      << "#define EHS_ONE ((" << W << ")1 << " << mu_bits << ")\n"
      << "#define EHS_DMAX ((" << W << ")" << qmax << ")\n\n"
      << tables << "\n"
      << replace_all(replace_all(kActivateQ, "@W@", W), "@D@", D) << D << " " << n.fn << "(" << D << " e_q, " << D
      << " de_q) {\n"
      << "  const ehs_activation ae = ehs_activate(ehs_ce, EHS_NE, e_q);\n"
      << "  const ehs_activation ad = ehs_activate(ehs_cde, EHS_NDE, de_q);\n"
      << "  " << W << " num = 0, den = 0, q;\n  int i, j;\n"
      << rule_loop(W, paired, w_expr, "w * (" + std::string(W) + ")" + term)
      << "  if (!(den > 0)) return 0;\n"
      << "  q = (num >= 0) ? (num + den / 2) / den : -((-num + den / 2) / den);\n"
      << "  if (q > EHS_DMAX) q = EHS_DMAX;\n"
      << "  if (q < -EHS_DMAX) q = -EHS_DMAX;\n"
      << "  return (" << D << ")q;\n}\n\n"
      << D << " ehs_" << P << "_from_real(double v, int frac) {\n"
      << "  const double s = ldexp(v, frac);\n"
      << "  if (!(s == s)) return 0;\n"
      << "  if (s >= " << qmax << ".0) return " << qmax << ";\n"
      << "  if (s <= " << -qmax - 1 << ".0) return (" << D << ")(" << -qmax << " - 1);\n"
      << "  return (" << D << ")floor(s + 0.5);\n}\n\n"
      << "double ehs_" << P << "_to_real(" << D << " q, int frac) { return ldexp((double)q, -frac); }\n";
  (void)bits;
  x.header = h.str();
  x.source = src.str();
  return x;
}

}  // namespace ehs
