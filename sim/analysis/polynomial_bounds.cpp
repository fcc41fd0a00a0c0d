#include "sim/analysis/polynomial_bounds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace balance::sim {

NoDelayBound gaussLucasBound(const Characteristic& ch) {
  NoDelayBound b;
  int top = -1;
  for (const auto& t : ch.terms) top = std::max(top, t.B.degree());
  const int n = ch.P0.degree();
  if (top + 1 > n || ch.terms.empty()) return b;
  b.applies = true;
  b.m = top + 1;
  b.bound = -1e300;
  for (const auto& z : ch.P0.derivative(b.m).roots()) b.bound = std::max(b.bound, z.real());
  if (ch.P0.derivative(b.m).degree() == 0) b.bound = -1e300;  // no roots: no bound
  return b;
}

namespace {

// Coefficient k as alpha + sum beta_g gain_g.
struct Affine {
  double alpha = 0.0;
  std::vector<double> beta;
};

// Is b = c * a for some c (with a != 0)? Returns c, or NaN.
double proportional(const std::vector<double>& a, const std::vector<double>& b) {
  double c = std::nan("");
  double scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    scale = std::max({scale, std::abs(a[i]), std::abs(b[i])});
  if (scale == 0.0) return c;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a[i]) > 1e-12 * scale) {
      const double ci = b[i] / a[i];
      if (std::isnan(c)) {
        c = ci;
      } else if (std::abs(ci - c) > 1e-9 * std::abs(c)) {
        return std::nan("");
      }
    } else if (std::abs(b[i]) > 1e-12 * scale) {
      return std::nan("");
    }
  }
  return c;
}

std::string term(const Characteristic& ch, const Affine& a, int k) {
  std::string s = "a" + std::to_string(k) + " = ";
  char buf[64];
  bool first = true;
  if (a.alpha != 0.0) {
    std::snprintf(buf, sizeof buf, "%.4g", a.alpha);
    s += buf;
    first = false;
  }
  for (std::size_t g = 0; g < a.beta.size(); ++g) {
    if (a.beta[g] == 0.0) continue;
    std::snprintf(buf, sizeof buf, "%s%.4g %s", first ? "" : " + ", a.beta[g],
                  ch.terms[g].gain.c_str());
    s += buf;
    first = false;
  }
  return s;
}

}  // namespace

std::string hurwitzSignObstruction(const Characteristic& ch) {
  int deg = ch.P0.degree();
  for (const auto& t : ch.terms) deg = std::max(deg, t.B.degree());
  std::vector<Affine> a(deg + 1);
  for (int k = 0; k <= deg; ++k) {
    a[k].alpha = ch.P0[k];
    for (const auto& t : ch.terms) a[k].beta.push_back(t.B[k]);
  }
  std::string positive, negative;  // why all-positive / all-negative is impossible
  for (int i = 0; i <= deg && (positive.empty() || negative.empty()); ++i) {
    for (int j = 0; j < i; ++j) {
      const double r = proportional(a[i].beta, a[j].beta);  // beta_j = r beta_i
      if (!(r < 0.0)) continue;
      // a_j - r a_i = alpha_j - r alpha_i (constant), with -r > 0.
      const double k = a[j].alpha - r * a[i].alpha;
      const std::string why = term(ch, a[i], i) + " and " + term(ch, a[j], j);
      if (k <= 0.0 && positive.empty()) positive = why;
      if (k >= 0.0 && negative.empty()) negative = why;
    }
  }
  if (positive.empty() || negative.empty()) return {};
  if (positive == negative) return positive + " cannot share a sign";
  return "all positive excluded by " + positive + "; all negative by " + negative;
}

}  // namespace balance::sim
