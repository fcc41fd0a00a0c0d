#include "sim/analysis/stabilizability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sim/analysis/best_gains.h"
#include "sim/analysis/critical_delay.h"
#include "sim/analysis/digital_design.h"
#include "sim/analysis/polynomial_bounds.h"
#include "sim/analysis/spectrum.h"
#include "sim/analysis/state_space.h"
#include "sim/model_code.h"
#include "sim/plant_registry.h"
#include "sim/trial_config.h"

namespace balance::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::vector<std::pair<std::string, double>> named(const Plant& p, Actuation a, const Gains& g,
                                                  const std::vector<std::string>& active) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, value] : listGains(p, a, g)) {
    for (const auto& n : active) {
      if (n == name) out.emplace_back(name, value);
    }
  }
  return out;
}

// A row's identity and its controllability (Kalman's rank of the linearization).
StabilizabilityRow newRow(const std::string& model, const Plant& p, Actuation a,
                          const std::string& delay) {
  StabilizabilityRow r;
  r.model = model;
  r.plant = std::string(plantName(p.kind()));
  r.actuation = std::string(actuationName(p.kind(), a));
  r.delay = delay;
  const StateSpace ss = stateSpace(p, a);
  r.state_size = ss.size();
  r.controllability_rank = controllabilityRank(ss);
  return r;
}

// Without delay: Delta = P0 + c is a polynomial.
void analyseUndelayed(const Plant& p, Actuation a, StabilizabilityRow& r) {
  std::vector<std::string> active;
  for (const auto& info : gainTable(p, a)) {
    if (!info.alias) active.push_back(info.name);
  }
  const Characteristic ch = characteristic(p, a).reduced(active);
  r.gains = join(active);
  r.type = "ordinary differential equation";
  const int n = ch.P0.degree();
  if (multipleRootObstacle(ch).empty() && static_cast<int>(ch.terms.size()) == n) {
    r.stabilizable = true;
    r.method = Method::AnySpectrum;
    r.detail = "the " + std::to_string(n) + " gains set every coefficient below lambda^" +
               std::to_string(n) + ": any root set can be placed (here: all at -1 1/s)";
    const auto d = multipleRootDesignAt(ch, LoopDelay{}, -1.0);
    r.best = -kInf;
    if (d) r.best_gains = named(p, a, d->gains, active);
    r.verdict = "stabilizable, with any decay rate";
    return;
  }
  const NoDelayBound gl = gaussLucasBound(ch);
  if (gl.applies && gl.bound >= -1e-12) {
    r.method = Method::GaussLucas;
    r.best = gl.bound;
    r.detail = "the gains reach only the coefficients below lambda^" + std::to_string(gl.m) +
               "; the roots of P0^(" + std::to_string(gl.m) + ") (rightmost " + fmt(gl.bound) +
               " 1/s) bound every gain set";
    r.verdict = "not stabilizable (proof)";
    return;
  }
  const std::string hs = hurwitzSignObstruction(ch);
  if (!hs.empty()) {
    r.method = Method::HurwitzSign;
    r.detail = hs;
    r.verdict = "not stabilizable (proof: Routh's necessary condition fails)";
  }
  // The search also gives the best value (and checks the proof numerically).
  SearchOptions o;
  o.random_starts = 24;
  const BestStability b = bestStability(ch, LoopDelay{}, o, true);
  r.best = b.abscissa;
  r.best_gains = named(p, a, b.gains, active);
  if (hs.empty()) {
    r.method = Method::NumericalSearch;
    r.stabilizable = b.abscissa < 0.0;
    r.verdict = r.stabilizable ? "stabilizable" : "no stable gain set found";
    r.detail = std::to_string(b.evaluations) + " spectra searched";
  }
}

// Gains of a delayed model by the degree of their term against deg P0.
struct GainClasses {
  std::vector<std::string> retarded, neutral, advanced;
};

GainClasses classify(const Plant& p, Actuation a) {
  GainClasses c;
  const Characteristic ch = characteristic(p, a);
  const int n = ch.P0.degree();
  for (const auto& t : ch.terms) {
    (t.B.degree() < n ? c.retarded : t.B.degree() == n ? c.neutral : c.advanced).push_back(t.gain);
  }
  return c;
}

void analyseDelayedGains(const Plant& p, Actuation a, DelayKernel kernel, const GainClasses& cls,
                         const StabilizabilityOptions& o, StabilizabilityRow& r);

void analyseDelayed(const Plant& p, Actuation a, DelayKernel kernel,
                    const StabilizabilityOptions& o, StabilizabilityRow& r) {
  analyseDelayedGains(p, a, kernel, classify(p, a), o, r);
}

void analyseDelayedGains(const Plant& p, Actuation a, DelayKernel kernel, const GainClasses& cls,
                         const StabilizabilityOptions& o, StabilizabilityRow& r) {
  std::vector<std::string> active = cls.retarded;
  active.insert(active.end(), cls.neutral.begin(), cls.neutral.end());
  r.gains = join(active);
  r.type = "retarded";
  if (!cls.neutral.empty()) r.type = "neutral if " + join(cls.neutral) + " != 0";
  if (!cls.advanced.empty()) {
    r.type += "; advanced if " + join(cls.advanced) +
              " != 0 (infinitely many unstable roots: set to 0 here)";
  }
  const Characteristic full = characteristic(p, a);
  const Characteristic ret = full.reduced(cls.retarded);
  const Characteristic all = full.reduced(active);
  // Structured: the retarded gains alone admit the verified optimum.
  if (cls.neutral.empty() && multipleRootObstacle(ret).empty()) {
    CriticalDelaySpec s;
    s.kernel = kernel;
    s.search = o.search;
    const CriticalDelay c = criticalDelay(ret, s);
    if (c.method == Method::MaximalMultiplicity) {
      r.method = Method::MaximalMultiplicity;
      r.stabilizable = c.verdict != DelayVerdict::NeverStable;
      r.tau_crit = c.verdict == DelayVerdict::Critical ? c.tau_crit : (r.stabilizable ? kInf : 0.0);
      r.verdict = c.verdict == DelayVerdict::Critical
                      ? "stabilizable for tau < " + fmt(c.tau_crit) + " s"
                  : c.verdict == DelayVerdict::AlwaysStable ? "stabilizable for every delay"
                                                            : "not stabilizable";
      r.detail = c.note;
      r.tau = o.report_delay;
      const BestStability b = bestStability(ret, LoopDelay{kernel, r.tau, 0.0}, o.search);
      r.best = b.abscissa;
      r.best_gains = named(p, a, b.gains, cls.retarded);
      return;
    }
  }
  // Otherwise: the best found at three delays (each with neutral gains, if any).
  r.method = Method::NumericalSearch;
  double best = kInf;
  int evaluations = 0;
  for (double tau : {0.01, o.report_delay, 1.0}) {
    const BestStability b = bestStability(all, LoopDelay{kernel, tau, 0.0}, o.search, true);
    evaluations += b.evaluations;
    if (tau == o.report_delay) {
      r.tau = tau;
      r.best = b.abscissa;
      r.best_gains = named(p, a, b.gains, active);
    }
    if (b.abscissa < 0.0 && b.unstable == 0) r.stabilizable = true;
    best = std::min(best, b.abscissa * tau);  // scale-free comparison
  }
  const BestStability design =
      bestStability(ret, LoopDelay{kernel, o.report_delay, 0.0}, SearchOptions{0, 0, 0, 1, 1, 1});
  r.verdict = r.stabilizable ? "stabilizable (found by search)" : "no stable gain set found";
  r.detail = "searched at tau = 0.01, " + fmt(o.report_delay) + ", 1 s (" +
             std::to_string(evaluations) + " spectra); best tau * abscissa " + fmt(best);
  if (design.structured && !design.dominant) {
    r.detail += "; the maximal-multiplicity root (" + fmt(design.design_s) + " 1/s at " +
                fmt(o.report_delay) + " s) is not the rightmost root";
  }
}

}  // namespace

std::vector<StabilizabilityRow> stabilizabilityTable(const StabilizabilityOptions& o) {
  std::vector<StabilizabilityRow> rows;
  const auto wanted = [&](const std::string& model) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), model) != o.only.end();
  };
  for (const char* code :
       {"1.1.1", "1.1.2", "1.2.1", "1.2.2", "1.3.1", "1.3.2", "1.4.1", "1.4.2", "2.1.1", "2.1.2",
        "2.2.1", "2.2.2", "2.3.1", "2.3.2", "2.4.1", "2.4.2"}) {
    if (!wanted(code)) continue;
    const ModelCode m = parseModelCode(code);
    const auto plant = makePlant(m.plant);
    StabilizabilityRow r = newRow(code, *plant, m.actuation, m.delayed ? "discrete" : "none");
    if (m.delayed) {
      analyseDelayed(*plant, m.actuation, DelayKernel{}, o, r);
    } else {
      analyseUndelayed(*plant, m.actuation, r);
    }
    rows.push_back(r);
  }
  const auto stick = makePlant(PlantKind::StickCart);
  for (const DelayKernel k : {DelayKernel{}, DelayKernel{DelayKernel::Kind::Gamma, 2}}) {
    if (!wanted("stick")) break;
    StabilizabilityRow r = newRow("stick", *stick, Actuation::Effort, formatKernel(k));
    StabilizabilityOptions so = o;
    so.report_delay = 0.05;
    analyseDelayedGains(*stick, Actuation::Effort, k, GainClasses{{"P", "D"}, {}, {}}, so, r);
    rows.push_back(r);
  }
  const auto wheel = makePlant(PlantKind::ReactionWheel);
  if (wanted("reaction-wheel")) {
    StabilizabilityRow r = newRow("reaction-wheel", *wheel, Actuation::Effort, "discrete");
    StabilizabilityOptions so = o;
    so.report_delay = 0.04;
    analyseDelayedGains(*wheel, Actuation::Effort, DelayKernel{},
                        GainClasses{{"Pphi", "Dphi", "Dpsi"}, {}, {}}, so, r);
    rows.push_back(r);
  }
  if (wanted("reaction-wheel")) {
    StabilizabilityRow r = newRow("reaction-wheel", *wheel, Actuation::Effort, "digital (T = tau)");
    r.gains = "Pphi, Dphi, Dpsi";
    r.type = "sampled-data map";
    const DigitalCritical c = criticalSamplingPeriod(
        *wheel, Actuation::Effort, {"Pphi", "Dphi", "Dpsi"}, 1, 1e-3, 1.0, o.search);
    r.stabilizable = c.verdict != DelayVerdict::NeverStable;
    r.tau_crit = c.found ? c.period_crit : 0.0;
    r.method = c.below.proven ? Method::GaussLucasMultipliers : Method::NumericalSearch;
    r.verdict = c.found ? "stabilizable for T = tau < " + fmt(c.period_crit) + " s" : c.note;
    r.detail = c.note;
    const DigitalBest b = bestDigital(*wheel, Actuation::Effort, {"Pphi", "Dphi", "Dpsi"},
                                      Sampling{0.04, 1}, o.search);
    r.tau = 0.04;
    r.best = b.proven ? b.bound : b.radius;
    r.best_gains = named(*wheel, Actuation::Effort, b.gains, {"Pphi", "Dphi", "Dpsi"});
    rows.push_back(r);
  }
  return rows;
}

}  // namespace balance::sim
