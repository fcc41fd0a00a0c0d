#include "sim/analysis/gain_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "sim/parallel.h"
#include "sim/rng.h"

namespace balance::sim {

namespace {

double safe(double v) {
  return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
}

}  // namespace

SearchResult nelderMead(const Objective& f, std::vector<double> x0, double step, int max_evals) {
  const int n = static_cast<int>(x0.size());
  SearchResult out;
  if (n == 0) {
    out.x = x0;
    out.value = safe(f(x0));
    out.evaluations = 1;
    return out;
  }
  std::vector<std::vector<double>> s(n + 1, x0);
  std::vector<double> v(n + 1);
  for (int i = 0; i < n; ++i) s[i + 1][i] += step;
  int evals = 0;
  for (int i = 0; i <= n; ++i, ++evals) v[i] = safe(f(s[i]));
  std::vector<int> idx(n + 1);
  const auto point = [&](const std::vector<double>& c, const std::vector<double>& w, double t) {
    std::vector<double> p(n);
    for (int k = 0; k < n; ++k) p[k] = c[k] + t * (w[k] - c[k]);
    return p;
  };
  while (evals < max_evals) {
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(),
              [&](int a, int b) { return v[a] < v[b] || (v[a] == v[b] && a < b); });
    const int best = idx[0], worst = idx[n], second = idx[n - 1];
    // Converged: the simplex has collapsed.
    double size = 0.0;
    for (int i = 0; i <= n; ++i) {
      for (int k = 0; k < n; ++k) size = std::max(size, std::abs(s[i][k] - s[best][k]));
    }
    if (size < 1e-10 * (1.0 + std::abs(s[best][0]))) break;
    std::vector<double> c(n, 0.0);
    for (int i = 0; i <= n; ++i) {
      if (i == worst) continue;
      for (int k = 0; k < n; ++k) c[k] += s[i][k] / n;
    }
    const auto xr = point(c, s[worst], -1.0);
    const double vr = safe(f(xr));
    ++evals;
    if (vr < v[best]) {
      const auto xe = point(c, s[worst], -2.0);
      const double ve = safe(f(xe));
      ++evals;
      if (ve < vr) {
        s[worst] = xe;
        v[worst] = ve;
      } else {
        s[worst] = xr;
        v[worst] = vr;
      }
    } else if (vr < v[second]) {
      s[worst] = xr;
      v[worst] = vr;
    } else {
      const bool outside = vr < v[worst];
      const auto xc = point(c, outside ? xr : s[worst], 0.5);
      const double vc = safe(f(xc));
      ++evals;
      if (vc < (outside ? vr : v[worst])) {
        s[worst] = xc;
        v[worst] = vc;
      } else {
        for (int i = 0; i <= n; ++i) {
          if (i == best) continue;
          s[i] = point(s[best], s[i], 0.5);
          v[i] = safe(f(s[i]));
          ++evals;
        }
      }
    }
  }
  const int b = static_cast<int>(std::min_element(v.begin(), v.end()) - v.begin());
  out.x = s[b];
  out.value = v[b];
  out.evaluations = evals;
  return out;
}

SearchResult multiStart(const Objective& f, const std::vector<std::vector<double>>& seeds, int dim,
                        const SearchOptions& o) {
  std::vector<std::vector<double>> starts = seeds;
  Rng rng(o.seed);
  for (int i = 0; i < o.random_starts; ++i) {
    std::vector<double> x(dim);
    for (double& xi : x) xi = o.spread * rng.normal();
    starts.push_back(x);
  }
  std::vector<SearchResult> results(starts.size());
  parallelFor(static_cast<int>(starts.size()), o.threads, [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    results[k] = nelderMead(f, starts[k], o.step, o.evaluations);
  });
  SearchResult best;
  best.value = std::numeric_limits<double>::infinity();
  if (!results.empty()) best.x = results.front().x;
  int total = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    total += results[i].evaluations;
    if (results[i].value < best.value) {
      best = results[i];
      best.best_start = static_cast<int>(i);
    }
  }
  best.evaluations = total;
  return best;
}

}  // namespace balance::sim
