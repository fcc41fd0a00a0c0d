#include "sim/analysis/best_gains.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/analysis/argument_count.h"
#include "sim/analysis/spectrum.h"

namespace balance::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::vector<double> gainScales(const Characteristic& ch, const LoopDelay& d) {
  const Polynomial H = ch.P0 * kernelDenominator(d.kernel, d.tau);
  double w0 = 0.0;
  for (const auto& z : ch.P0.roots()) w0 = std::max(w0, std::abs(z));
  const double total = d.tau + d.dead_time;
  if (total > 0.0) w0 = std::max(w0, 1.0 / total);
  if (!(w0 > 0.0)) w0 = 1.0;
  const std::complex<double> lam(0.0, w0);
  std::vector<double> s;
  for (const auto& t : ch.terms) {
    const double b = std::abs(t.B(lam));
    s.push_back(b > 0.0 ? std::abs(H(lam)) / b : 1.0);
  }
  return s;
}

Gains gainsFromSearch(const Characteristic& ch, const std::vector<double>& scales,
                      const std::vector<double>& x) {
  Gains g;
  for (std::size_t i = 0; i < ch.terms.size(); ++i) {
    const auto& t = ch.terms[i];
    (t.order == 0 ? g.P : g.D)[t.coordinate] = scales[i] * x[i];
  }
  return g;
}

std::vector<double> searchFromGains(const Characteristic& ch, const std::vector<double>& scales,
                                    const Gains& g) {
  std::vector<double> x;
  for (std::size_t i = 0; i < ch.terms.size(); ++i) {
    const auto& t = ch.terms[i];
    x.push_back((t.order == 0 ? g.P : g.D)[t.coordinate] / scales[i]);
  }
  return x;
}

double abscissaObjective(const Characteristic& ch, const LoopDelay& d,
                         const std::vector<double>& scales, const std::vector<double>& x) {
  const QuasiPolynomial f = closedLoop(ch, gainsFromSearch(ch, scales, x), d);
  SpectrumOptions o;
  o.clusters = false;
  o.max_nodes = 48;  // the search's cheap view; its result is re-checked with a certified spectrum
  const Spectrum sp = rightmostRoots(f, o);
  if (sp.type == DelayType::Advanced) return kInf;
  double a = sp.abscissa;
  // An eigenvalue that would not refine still stands for a root near it: never let the
  // search profit from a failure.
  for (const auto& u : sp.unrefined) a = std::max(a, u.lambda.real());
  if (!sp.certified && sp.roots.empty()) return kInf;
  // A polynomial has all its roots found or the evaluation failed: without this the search
  // ran to huge gains where the companion matrix's eigenvalues no longer refine (model 2.3.1:
  // two unrefined eigenvalues left of the axis, two roots right of it by the argument
  // principle, and a "best" abscissa of -4.3 against a Hurwitz-sign proof).
  if (sp.nodes == 0 && !sp.certified) return kInf;
  return std::isfinite(a) ? a : kInf;
}

bool designIsDominant(const Characteristic& ch, const LoopDelay& d,
                      const MultipleRootDesign& design) {
  const QuasiPolynomial f = closedLoop(ch, design.gains, d);
  const Spectrum sp = rightmostRoots(f);
  if (!sp.certified) return false;
  const double s = design.s;
  const double near = 1e-2 * (1.0 + std::abs(s));
  const RootCluster* cluster = nullptr;
  for (const auto& c : sp.clusters) {
    if (std::abs(c.center - s) < near && c.verified && c.count == design.multiplicity) cluster = &c;
  }
  if (cluster == nullptr) return false;
  // Every root outside the cluster lies left of it, and nothing is right of the cluster.
  for (const auto& r : sp.roots) {
    if (std::abs(r.lambda - cluster->center) > cluster->radius && r.lambda.real() >= s)
      return false;
  }
  const ArgumentCount right = countRootsRightOf(f, s + cluster->radius);
  return right.valid && !right.on_line && right.right == 0;
}

BestStability bestStability(const Characteristic& ch, const LoopDelay& d, const SearchOptions& o,
                            bool search_even_if_dominant) {
  BestStability b;
  b.tau = d.tau;
  const std::vector<double> scales = gainScales(ch, d);
  std::vector<std::vector<double>> seeds;
  std::optional<MultipleRootDesign> design;
  if (multipleRootObstacle(ch).empty()) design = maximalMultiplicityDesign(ch, d);
  if (design) {
    b.structured = true;
    b.design_s = design->s;
    b.multiplicity = design->multiplicity;
    b.dominant = designIsDominant(ch, d, *design);
    if (d.discreteDelay() == 0.0) {
      // Polynomial: Gauss-Lucas bounds every gain set by the rightmost root of H^(m).
      const Polynomial H = ch.P0 * kernelDenominator(d.kernel, d.tau);
      double bound = -kInf;
      for (const auto& z : multiplicityConditionRoots(H, 0.0, static_cast<int>(ch.terms.size()))) {
        bound = std::max(bound, z.real());
      }
      b.lower_bound = bound;
      b.proven = b.dominant && std::abs(bound - design->s) <= 1e-9 * (1.0 + std::abs(bound));
    }
    seeds.push_back(searchFromGains(ch, scales, design->gains));
    // Placed roots right of the optimum: robust starting points for the search.
    for (double f : {0.5, 0.25}) {
      const auto placed = multipleRootDesignAt(ch, d, f * design->s);
      if (placed) seeds.push_back(searchFromGains(ch, scales, placed->gains));
    }
  }
  if (b.dominant && !search_even_if_dominant) {
    b.method = Method::MaximalMultiplicity;
    b.gains = design->gains;
    b.abscissa = design->s;
  } else {
    seeds.push_back(std::vector<double>(ch.terms.size(), 0.0));
    const SearchResult r = multiStart(
        [&](const std::vector<double>& x) { return abscissaObjective(ch, d, scales, x); }, seeds,
        static_cast<int>(ch.terms.size()), o);
    b.evaluations = r.evaluations;
    if (b.dominant && !(r.value < design->s)) {
      b.method = Method::MaximalMultiplicity;
      b.gains = design->gains;
      b.abscissa = design->s;
    } else {
      b.method = Method::NumericalSearch;
      b.gains = gainsFromSearch(ch, scales, r.x);
      const Spectrum sp = rightmostRoots(closedLoop(ch, b.gains, d));
      b.abscissa = sp.abscissa;
      for (const auto& u : sp.unrefined) b.abscissa = std::max(b.abscissa, u.lambda.real());
      if (sp.nodes == 0 && !sp.certified) b.abscissa = kInf;  // not every root found: no claim
    }
  }
  const ArgumentCount c = countRootsRightOf(closedLoop(ch, b.gains, d), 0.0);
  b.unstable = c.valid && !c.on_line ? c.right : -1;
  return b;
}

}  // namespace balance::sim
