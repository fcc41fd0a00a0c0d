#include "sim/analysis/continued_spectrum.h"

#include <algorithm>
#include <cmath>

namespace balance::sim {

namespace {

using C = std::complex<double>;

// Roots this close are one root found twice, or a near-double root: both leave the count to
// the from-scratch path.
bool close(C a, C b) {
  return std::abs(a - b) <= 1e-7 * (1.0 + std::abs(a));
}

int multiplicity(const CharacteristicRoot& r) {
  return r.lambda.imag() == 0.0 ? 1 : 2;
}

}  // namespace

std::optional<ContinuedSpectrum> continueSpectrum(const QuasiPolynomial& f, double x,
                                                  const std::vector<C>& seeds,
                                                  const std::vector<LineCounter>& levels,
                                                  std::vector<LineAnchor>& anchors,
                                                  double residual_tol) {
  if (seeds.empty() || levels.empty()) return std::nullopt;
  anchors.resize(levels.size());
  ContinuedSpectrum out;
  for (const C& z0 : seeds) {
    CharacteristicRoot r = refineRoot(f, z0);
    // A seed that fails, or lands on a root another seed found, is dropped: if a root right
    // of the line is missing because of it, the count below says so.
    if (!(r.residual <= residual_tol) || !std::isfinite(std::abs(r.lambda))) continue;
    if (r.lambda.imag() < 0.0) r.lambda = std::conj(r.lambda);
    bool dup = false;
    for (const auto& u : out.roots) dup = dup || close(u.lambda, r.lambda);
    if (!dup) out.roots.push_back(r);
  }
  if (out.roots.empty()) return std::nullopt;
  std::sort(out.roots.begin(), out.roots.end(),
            [](const CharacteristicRoot& a, const CharacteristicRoot& b) {
              if (a.lambda.real() != b.lambda.real()) return a.lambda.real() > b.lambda.real();
              return a.lambda.imag() > b.lambda.imag();
            });
  out.abscissa = out.roots.front().lambda.real();
  for (const auto& r : out.roots) {
    const double re = r.lambda.real();
    if (std::abs(re) <= 2e-9 * (1.0 + std::abs(r.lambda))) return std::nullopt;
    if (re > 0.0) out.unstable += multiplicity(r);
  }
  // The highest level below min(0, abscissa) whose line keeps clear of every root found by a
  // tenth of the gap to the next level (closer roots make the walk along the line slow).
  const double top = std::min(0.0, out.abscissa);
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const double sigma = levels[k].sigma();
    if (!(sigma < top)) continue;
    const double gap = k + 1 < levels.size() ? sigma - levels[k + 1].sigma() : std::abs(sigma);
    bool clear = true;
    int right = 0;
    for (const auto& r : out.roots) {
      const double d = r.lambda.real() - sigma;
      clear = clear && std::abs(d) > 0.1 * gap;
      if (d > 0.0) right += multiplicity(r);
    }
    if (!clear) continue;
    LineAnchor& a = anchors[k];
    if (!(a.reach > 0.0 && std::abs(x - a.x) < 0.5 * a.reach)) {
      const std::optional<LineCount> n = levels[k].count(f);
      if (!n) return std::nullopt;
      a = {x, n->reach, n->right};
      out.walked = true;
    }
    if (a.right != right) return std::nullopt;
    out.line = sigma;
    return out;
  }
  return std::nullopt;
}

}  // namespace balance::sim
