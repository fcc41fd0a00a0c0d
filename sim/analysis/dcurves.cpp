#include "sim/analysis/dcurves.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace balance::sim {

namespace {

using C = std::complex<double>;

struct Terms {
  Polynomial rest;    // c with the axes' gains set to zero
  Polynomial Bx, By;  // per unit of the axis value (scale included)
};

Terms termsOf(const DCurveSpec& s) {
  Terms t;
  Gains g = s.fixed;
  gainRef(g, s.x) = 0.0;
  gainRef(g, s.y) = 0.0;
  t.rest = s.ch.delayedPolynomial(g);
  for (const auto& term : s.ch.terms) {
    if (term.coordinate == s.x.coordinate && term.order == s.x.order) t.Bx = term.B * s.x.scale;
    if (term.coordinate == s.y.coordinate && term.order == s.y.order) t.By = term.B * s.y.scale;
  }
  return t;
}

std::optional<DCurvePoint> solveAt(const DCurveSpec& s, const Terms& t, double w) {
  const C lam(0.0, w);
  const C E = s.delay.transform(lam);
  const C ax = E * t.Bx(lam), ay = E * t.By(lam);
  const C rhs = -(s.ch.P0(lam) + E * t.rest(lam));
  const double det = ax.real() * ay.imag() - ay.real() * ax.imag();
  if (!(std::abs(det) > 1e-12 * std::abs(ax) * std::abs(ay))) return std::nullopt;
  DCurvePoint p;
  p.omega = w;
  p.x = (rhs.real() * ay.imag() - ay.real() * rhs.imag()) / det;
  p.y = (ax.real() * rhs.imag() - rhs.real() * ax.imag()) / det;
  return p;
}

}  // namespace

double crossingFrequencyBound(const DCurveSpec& s) {
  const Terms t = termsOf(s);
  const double gx = std::max(std::abs(s.window.x_lo), std::abs(s.window.x_hi)) * 1.5;
  const double gy = std::max(std::abs(s.window.y_lo), std::abs(s.window.y_hi)) * 1.5;
  const Polynomial& P0 = s.ch.P0;
  const int n = P0.degree();
  const auto fits = [&](double r) {  // true if no crossing at |omega| >= r is possible
    double p = std::abs(P0[n]) * std::pow(r, n);
    for (int k = 0; k < n; ++k) p -= std::abs(P0[k]) * std::pow(r, k);
    double c = 0.0;
    const int m = std::max({t.rest.degree(), t.Bx.degree(), t.By.degree()});
    for (int k = 0; k <= m; ++k) {
      c += (std::abs(t.rest[k]) + gx * std::abs(t.Bx[k]) + gy * std::abs(t.By[k])) * std::pow(r, k);
    }
    return p > c;
  };
  double r = 1.0;
  while (!fits(r) && r < 1e7) r *= 1.25;
  return r;
}

std::vector<DCurve> dCurves(const DCurveSpec& s) {
  std::vector<DCurve> out;
  const Terms t = termsOf(s);
  const Window& w = s.window;
  const double wx = w.x_hi - w.x_lo, wy = w.y_hi - w.y_lo;
  const auto inside = [&](const DCurvePoint& p) {
    return p.x >= w.x_lo - 0.5 * wx && p.x <= w.x_hi + 0.5 * wx && p.y >= w.y_lo - 0.5 * wy &&
           p.y <= w.y_hi + 0.5 * wy;
  };
  // omega = 0: P0(0) + c_rest(0) + x Bx(0) + y By(0) = 0 (E(0) = 1).
  const double c0 = s.ch.P0[0] + t.rest[0], bx = t.Bx[0], by = t.By[0];
  if (by != 0.0 || bx != 0.0) {
    DCurve line;
    line.zero_frequency = true;
    for (int i = 0; i <= 1; ++i) {
      DCurvePoint p;
      if (std::abs(by) >= std::abs(bx) * 1e-12 && by != 0.0) {
        p.x = w.x_lo - 0.5 * wx + 2.0 * wx * i;
        p.y = -(c0 + bx * p.x) / by;
      } else {
        p.y = w.y_lo - 0.5 * wy + 2.0 * wy * i;
        p.x = -c0 / bx;
      }
      line.points.push_back(p);
    }
    out.push_back(line);
  }
  // omega > 0, adaptively: bisect where consecutive points are far apart on the window.
  const double wmax = s.omega_max > 0.0 ? s.omega_max : crossingFrequencyBound(s);
  const int M = std::max(16, s.samples);
  std::vector<std::optional<DCurvePoint>> pts;
  const auto far = [&](const DCurvePoint& a, const DCurvePoint& b) {
    return std::hypot((a.x - b.x) / wx, (a.y - b.y) / wy) > 0.005;
  };
  std::optional<DCurvePoint> prev;
  for (int i = 1; i <= M; ++i) {
    const double om = wmax * i / M;
    const auto p = solveAt(s, t, om);
    if (prev && p && far(*prev, *p) && (inside(*prev) || inside(*p))) {
      // Refine between prev and p (bounded depth), in order.
      std::vector<std::pair<double, double>> stack{{prev->omega, om}};
      std::vector<DCurvePoint> mids;
      int budget = 4096;
      while (!stack.empty() && budget-- > 0) {
        auto [a, b] = stack.back();
        stack.pop_back();
        const auto pa = solveAt(s, t, a), pb = solveAt(s, t, b);
        const double m = 0.5 * (a + b);
        const auto pm = solveAt(s, t, m);
        if (!pa || !pb || !pm) continue;
        if ((far(*pa, *pm) || far(*pm, *pb)) && b - a > 1e-9 * wmax) {
          stack.push_back({m, b});
          stack.push_back({a, m});
        } else {
          mids.push_back(*pm);
        }
      }
      std::sort(mids.begin(), mids.end(),
                [](const auto& a, const auto& b) { return a.omega < b.omega; });
      for (const auto& m : mids) pts.emplace_back(m);
    }
    pts.push_back(p);
    prev = p;
  }
  DCurve cur;
  for (const auto& p : pts) {
    if (p && inside(*p)) {
      cur.points.push_back(*p);
    } else if (!cur.points.empty()) {
      out.push_back(cur);
      cur.points.clear();
    }
  }
  if (!cur.points.empty()) out.push_back(cur);
  return out;
}

}  // namespace balance::sim
