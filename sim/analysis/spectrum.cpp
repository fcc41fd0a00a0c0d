#include "sim/analysis/spectrum.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/analysis/eigenvalues.h"

namespace balance::sim {

namespace {

using C = std::complex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Eigenvalues of the collocated generator with |lambda| h below this times N are accurate
// enough for Newton to converge to the root they approximate (measured on the stick and
// model 2.4.2: relative error <= 1e-3 there, <= 1e-8 below half of it).
constexpr double kResolvedPerNode = 0.75;
constexpr int kMinNodes = 8;

// Chebyshev differentiation matrix on x_j = cos(j pi / N), j = 0..N (Trefethen, Spectral
// Methods in MATLAB, ch. 6), diagonal by the negative-sum trick.
Eigen::MatrixXd chebyshevDifferentiation(int N) {
  Eigen::VectorXd x(N + 1), c(N + 1);
  for (int j = 0; j <= N; ++j) {
    x[j] = std::cos(std::numbers::pi * j / N);
    c[j] = ((j == 0 || j == N) ? 2.0 : 1.0) * ((j % 2) ? -1.0 : 1.0);
  }
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(N + 1, N + 1);
  for (int i = 0; i <= N; ++i) {
    double row = 0.0;
    for (int j = 0; j <= N; ++j) {
      if (i == j) continue;
      D(i, j) = (c[i] / c[j]) / (x[i] - x[j]);
      row += D(i, j);
    }
    D(i, i) = -row;
  }
  return D;
}

// A typical root size: max over the coefficients of |c_k / q_n|^(1/(n-k)) (a Fujiwara-type
// bound: every root of a polynomial is below twice it). Scaling lambda by it keeps the
// companion matrix's entries <= 1.
double rootScale(const QuasiPolynomial& f) {
  const int n = f.Q.degree();
  const double qn = std::abs(f.Q[n]);
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    s = std::max(s, std::pow(std::abs(f.Q[k]) / qn, 1.0 / (n - k)));
    if (k <= f.R.degree()) s = std::max(s, std::pow(std::abs(f.R[k]) / qn, 1.0 / (n - k)));
  }
  return s > 0.0 && std::isfinite(s) ? s : 1.0;
}

// Eigenvalues of the scaled companion matrix of a polynomial (its roots).
std::vector<C> polynomialRoots(const Polynomial& p) {
  const int n = p.degree();
  if (n < 1) return {};
  QuasiPolynomial f;
  f.Q = p;
  const double s = rootScale(f);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (int k = 0; k < n; ++k) A(n - 1, k) = -p[k] * std::pow(s, k - n) / p[n];
  const Eigen::VectorXcd ev = eigenvalues(A);
  std::vector<C> out;
  for (int i = 0; i < n; ++i) out.push_back(ev[i] * s);
  return out;
}

// Eigenvalues of the generator collocated at N + 1 Chebyshev nodes (see spectrum.h).
std::vector<C> generatorEigenvalues(const QuasiPolynomial& f, int N) {
  const int n = f.Q.degree();
  const double s = rootScale(f);
  const double qn = f.Q[n];
  const double ht = f.h * s;  // the delay in scaled time
  const Eigen::MatrixXd D = chebyshevDifferentiation(N) * (2.0 / ht);
  const int size = n * (N + 1);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(size, size);
  // Row block 0: the equation itself at theta = 0.
  for (int i = 0; i + 1 < n; ++i) G(i, i + 1) = 1.0;
  for (int k = 0; k < n; ++k) {
    G(n - 1, k) = -f.Q[k] * std::pow(s, k - n) / qn;
    G(n - 1, n * N + k) = -f.R[k] * std::pow(s, k - n) / qn;
  }
  if (f.type() == DelayType::Neutral) {
    // -r_n y^(n)(t - h): the derivative of the last component at theta = -h.
    const double rn = -f.R[n] / qn;
    for (int k = 0; k <= N; ++k) G(n - 1, n * k + n - 1) += rn * D(N, k);
  }
  // Row blocks 1..N: the derivative of the interpolant at the other nodes.
  for (int j = 1; j <= N; ++j) {
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < n; ++i) G(n * j + i, n * k + i) = D(j, k);
    }
  }
  const Eigen::VectorXcd ev = eigenvalues(G);
  std::vector<C> out;
  out.reserve(size);
  for (int i = 0; i < size; ++i) out.push_back(ev[i] * s);
  return out;
}

double residualOf(const QuasiPolynomial& f, C z) {
  const double sc = f.scale(z);
  return sc > 0.0 ? std::abs(f(z)) / sc : std::abs(f(z));
}

bool sameRoot(C a, C b) {
  return std::abs(a - b) <= 1e-11 * (1.0 + std::abs(a));
}

void sortRightmostFirst(std::vector<CharacteristicRoot>& r) {
  std::sort(r.begin(), r.end(), [](const CharacteristicRoot& a, const CharacteristicRoot& b) {
    if (a.lambda.real() != b.lambda.real()) return a.lambda.real() > b.lambda.real();
    return a.lambda.imag() > b.lambda.imag();
  });
}

// Groups roots closer than 2 % of their size (single linkage) and verifies each group of two
// or more by the winding number on a circle around it.
void findClusters(const QuasiPolynomial& f, Spectrum& sp) {
  const int n = static_cast<int>(sp.roots.size());
  std::vector<int> group(n, -1);
  int groups = 0;
  for (int i = 0; i < n; ++i) {
    if (group[i] >= 0) continue;
    group[i] = groups;
    for (bool grew = true; grew;) {
      grew = false;
      for (int j = 0; j < n; ++j) {
        if (group[j] >= 0) continue;
        for (int k = 0; k < n; ++k) {
          if (group[k] != groups) continue;
          const C a = sp.roots[k].lambda, b = sp.roots[j].lambda;
          if (std::abs(a - b) <= 0.02 * (1.0 + std::abs(a))) {
            group[j] = groups;
            grew = true;
            break;
          }
        }
      }
    }
    ++groups;
  }
  for (int gi = 0; gi < groups; ++gi) {
    std::vector<int> members;
    for (int i = 0; i < n; ++i) {
      if (group[i] == gi) members.push_back(i);
    }
    if (members.size() < 2) continue;
    C center = 0.0;
    for (int i : members) center += sp.roots[i].lambda;
    center /= static_cast<double>(members.size());
    double spread = 0.0;
    for (int i : members) spread = std::max(spread, std::abs(sp.roots[i].lambda - center));
    // The circle must stay clear of the other roots, and |Delta| on it must stand above the
    // rounding noise (a k-fold root leaves |Delta| ~ |lambda - s|^k, below the noise within
    // ~ eps^(1/k) of s): grow it from twice the spread until the winding number is defined.
    double clear = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      if (group[i] != gi) clear = std::min(clear, std::abs(sp.roots[i].lambda - center));
    }
    RootCluster c;
    c.center = center;
    c.radius = std::max(2.0 * spread, 1e-9 * (1.0 + std::abs(center)));
    c.count = -1;
    for (int grow = 0; grow < 40 && c.radius < 0.5 * clear; ++grow, c.radius *= 1.5) {
      c.count = rootsInCircle(f, center, c.radius);
      if (c.count >= 0) break;
    }
    c.verified = c.count == static_cast<int>(members.size());
    if (c.count > 0 && c.count < static_cast<int>(members.size())) {
      // More refined roots than the winding number allows: spurious eigenvalues of the
      // discretization refined into the noise ball of a multiple root. The circle holds
      // exactly `count` roots: keep that many, at the centre.
      for (std::size_t k = 0; k < members.size(); ++k) {
        sp.roots[members[k]].cluster = -1;  // marked for removal
      }
      for (int k = 0; k < c.count; ++k) {
        CharacteristicRoot r;
        r.lambda = center.imag() == 0.0 || std::abs(center.imag()) > c.radius
                       ? center
                       : C(center.real(), 0.0);
        r.residual = residualOf(f, r.lambda);
        r.cluster = -2;  // placeholder, numbered below
        sp.roots.push_back(r);
      }
      c.verified = true;
      c.merged = true;
    }
    sp.clusters.push_back(c);
    for (int i : members) {
      if (sp.roots[i].cluster >= 0) sp.roots[i].cluster = static_cast<int>(sp.clusters.size());
    }
    for (auto& r : sp.roots) {
      if (r.cluster == -2) r.cluster = static_cast<int>(sp.clusters.size());
    }
  }
  sp.roots.erase(std::remove_if(sp.roots.begin(), sp.roots.end(),
                                [](const CharacteristicRoot& r) { return r.cluster == -1; }),
                 sp.roots.end());
  sortRightmostFirst(sp.roots);
}

void summarize(Spectrum& sp) {
  sp.abscissa = -kInf;
  sp.unstable = 0;
  sp.on_axis = false;
  for (const auto& r : sp.roots) {
    sp.abscissa = std::max(sp.abscissa, r.lambda.real());
    const double axis_tol = 1e-9 * (1.0 + std::abs(r.lambda));
    if (std::abs(r.lambda.real()) <= axis_tol) {
      sp.on_axis = true;
    } else if (r.lambda.real() > 0.0) {
      ++sp.unstable;
    }
  }
}

// Refines the eigenvalues with Im >= 0 inside the disk and adds the conjugates. A complex
// eigenvalue stands for a conjugate pair: if it refines onto the real axis, both members did
// (a double real root, or two close ones), so it counts twice. With `dedupe`, a root that
// another eigenvalue already refined to is dropped (spurious eigenvalues of the
// discretization may converge onto a genuine root).
void collect(const QuasiPolynomial& f, const std::vector<C>& eigenvalues, double radius,
             const SpectrumOptions& o, bool dedupe, Spectrum& sp) {
  struct Found {
    CharacteristicRoot root;
    int source;
  };
  std::vector<Found> found;
  int source = 0;
  for (const C& z0 : eigenvalues) {
    ++source;
    const bool pair = std::abs(z0.imag()) > 1e-12 * std::abs(z0);
    if (pair && z0.imag() < 0.0) continue;
    if (std::abs(z0) > radius) continue;
    CharacteristicRoot r = refineRoot(f, z0);
    if (!(r.residual <= o.residual_tol) || !std::isfinite(std::abs(r.lambda))) {
      sp.rejected += pair ? 2 : 1;
      sp.unrefined.push_back({z0, r.residual, 0});
      continue;
    }
    if (r.lambda.imag() < 0.0) r.lambda = std::conj(r.lambda);
    std::vector<CharacteristicRoot> members{r};
    if (r.lambda.imag() != 0.0) {
      CharacteristicRoot c = r;
      c.lambda = std::conj(r.lambda);
      members.push_back(c);
    } else if (pair) {
      members.push_back(r);
    }
    for (const auto& m : members) {
      bool dup = false;
      if (dedupe) {
        for (auto& u : found) {
          if (u.source != source && sameRoot(u.root.lambda, m.lambda)) {
            dup = true;
            if (m.residual < u.root.residual) u.root.residual = m.residual;
            break;
          }
        }
      }
      if (!dup) found.push_back({m, source});
    }
  }
  for (const auto& u : found) sp.roots.push_back(u.root);
  sortRightmostFirst(sp.roots);
}

int nodesFor(double radius, double h, const SpectrumOptions& o) {
  const double want = std::ceil(radius * h / kResolvedPerNode) + 4;
  if (!std::isfinite(want)) return o.max_nodes;
  return std::clamp(static_cast<int>(want), kMinNodes, o.max_nodes);
}

}  // namespace

double rootRadiusBound(const QuasiPolynomial& f, double sigma) {
  const int n = f.Q.degree();
  if (n < 0) return kInf;
  const double damp = f.R.isZero() ? 0.0 : std::exp(-sigma * f.h);
  const int m = f.R.degree();
  if (m > n && damp > 0.0) return kInf;
  // g(r) / r^n = |q_n| - damp |r_n| - (positive terms decreasing in r): increasing in r.
  const auto g = [&](double r) {
    double v = std::abs(f.Q[n]) * std::pow(r, n);
    for (int k = 0; k < n; ++k) v -= std::abs(f.Q[k]) * std::pow(r, k);
    for (int k = 0; k <= m; ++k) v -= damp * std::abs(f.R[k]) * std::pow(r, k);
    return v;
  };
  if (m == n && damp * std::abs(f.R[n]) >= std::abs(f.Q[n])) return kInf;
  double hi = 1.0;
  while (!(g(hi) > 0.0)) {
    hi *= 2.0;
    if (hi > 1e300) return kInf;
  }
  double lo = 0.0;
  for (int i = 0; i < 100 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0.0 ? hi : lo) = mid;
  }
  return hi;
}

namespace {

CharacteristicRoot newtonFrom(const QuasiPolynomial& f, C z0);

}  // namespace

CharacteristicRoot refineRoot(const QuasiPolynomial& f, C z0) {
  CharacteristicRoot r = newtonFrom(f, z0);
  // From a real start Newton stays on the real axis; if it stalls there (at a critical point
  // between crowded roots, often a complex pair close to the axis), start off the axis.
  if (r.residual > 1e-12 && r.lambda.imag() == 0.0) {
    for (double rel : {1e-6, 1e-4, 1e-2}) {
      const double a = std::max(std::abs(r.lambda), 1e-300);
      const CharacteristicRoot c = newtonFrom(f, C(r.lambda.real(), rel * a));
      if (c.residual < r.residual) r = c;
      if (r.residual <= 1e-12) break;
    }
    if (r.lambda.imag() < 0.0) r.lambda = std::conj(r.lambda);
  }
  return r;
}

namespace {

CharacteristicRoot newtonFrom(const QuasiPolynomial& f, C z0) {
  // Newton's iteration, damped when a step does not reduce the residual. Near a k-fold root
  // Newton converges linearly with ratio (k-1)/k; once that shows, the step is multiplied by
  // the estimated k (quadratic again). Schroeder's iteration would not need k, but it has the
  // critical points of Delta as fixed points, and where roots crowd it stalls there.
  C z = z0;
  double res = residualOf(f, z);
  double prev_step = 0.0;
  double m = 1.0;
  for (int it = 0; it < 100 && res > 1e-15; ++it) {
    C d[3];
    f.derivatives(z, d);
    if (d[1] == C(0.0)) break;
    const C step = m * d[0] / d[1];
    C next = z;
    double rnext = res;
    for (double t = 1.0; t > 1e-3; t *= 0.5) {
      const C zt = z - t * step;
      const double rt = residualOf(f, zt);
      if (rt < res) {
        next = zt;
        rnext = rt;
        break;
      }
    }
    if (!(rnext < res)) {
      if (m > 1.0) {
        m = 1.0;  // the multiplicity guess overshoots: back to plain Newton
        continue;
      }
      break;  // no progress: at the rounding noise (or lost)
    }
    const double size = std::abs(next - z);
    if (m == 1.0 && it >= 2 && prev_step > 0.0) {
      const double ratio = size / prev_step;
      if (ratio > 0.3 && ratio < 0.95) m = std::clamp(std::round(1.0 / (1.0 - ratio)), 2.0, 12.0);
    }
    prev_step = size;
    z = next;
    res = rnext;
    if (size <= 4e-16 * std::abs(z)) break;
  }
  // A real root of a real function: drop the rounding-noise imaginary part if that is as good.
  if (z.imag() != 0.0 && std::abs(z.imag()) <= 1e-9 * std::abs(z)) {
    C x(z.real(), 0.0);
    double rx = residualOf(f, x);
    for (int it = 0; it < 40 && rx > 1e-15; ++it) {
      C d[3];
      f.derivatives(x, d);
      if (d[1] == C(0.0)) break;
      const C next(x.real() - (d[0] / d[1]).real(), 0.0);
      const double rnext = residualOf(f, next);
      if (!(rnext < rx)) break;
      x = next;
      rx = rnext;
    }
    if (rx <= std::max(10.0 * res, 1e-13)) {
      z = x;
      res = rx;
    }
  }
  return {z, res, 0};
}

}  // namespace

int rootsInCircle(const QuasiPolynomial& f, C center, double radius) {
  const auto at = [&](double t) { return center + radius * std::polar(1.0, t); };
  const int samples = 256;
  double total = 0.0;
  C prev = f(at(0.0));
  for (int k = 1; k <= samples; ++k) {
    const double t0 = 2 * std::numbers::pi * (k - 1) / samples;
    const double t1 = 2 * std::numbers::pi * k / samples;
    // Subdivide where the phase moves fast, so no winding is missed.
    double t = t0;
    double dt = t1 - t0;
    while (t < t1 - 1e-15) {
      // Phase rate bound |f'/f| radius per unit angle (see argument_count.cpp).
      C d[3];
      f.derivatives(at(t), d);
      const double rate = std::abs(d[1] / d[0]) * radius;
      if (rate > 0.0 && std::isfinite(rate)) dt = std::min(dt, 0.2 / rate);
      const double tn = std::min(t + dt, t1);
      const C next = f(at(tn));
      if (std::abs(next) <= 1e-10 * f.scale(at(tn))) return -1;
      const double dphi = std::arg(next / prev);
      if (std::abs(dphi) > 0.5 && dt > 1e-9) {
        dt *= 0.25;
        continue;
      }
      total += dphi;
      prev = next;
      t = tn;
      dt = t1 - t0;
    }
  }
  return static_cast<int>(std::lround(total / (2 * std::numbers::pi)));
}

namespace {

// The roots found are all the polynomial's roots, with multiplicity, if prod (lambda - r_i)
// equals p / lead coefficient by coefficient. Newton from an inaccurate eigenvalue can land
// on a root another eigenvalue already found (two copies, the true root lost): the count
// alone does not see that. Each coefficient is compared on the scale of prod (lambda + |r_i|),
// the size of the terms that make it up.
bool rootsReproduce(const Polynomial& p, const std::vector<CharacteristicRoot>& roots) {
  const int n = p.degree();
  if (static_cast<int>(roots.size()) != n) return false;
  std::vector<C> c{C(1.0)};
  std::vector<double> m{1.0};
  for (const auto& r : roots) {
    std::vector<C> next(c.size() + 1, C(0.0));
    std::vector<double> mnext(m.size() + 1, 0.0);
    for (std::size_t k = 0; k < c.size(); ++k) {
      next[k + 1] += c[k];
      next[k] -= r.lambda * c[k];
      mnext[k + 1] += m[k];
      mnext[k] += std::abs(r.lambda) * m[k];
    }
    c = std::move(next);
    m = std::move(mnext);
  }
  const double lead = p[n];
  for (int k = 0; k < n; ++k) {
    if (std::abs(c[k] - p[k] / lead) > 1e-6 * m[k] + 1e-300) return false;
  }
  return true;
}

}  // namespace

Spectrum rightmostRoots(const QuasiPolynomial& f, const SpectrumOptions& o) {
  Spectrum sp;
  sp.type = f.type();
  if (f.Q.degree() < 1) {
    sp.note = "the characteristic function has no roots (degree < 1)";
    sp.abscissa = -kInf;
    return sp;
  }
  if (sp.type == DelayType::Advanced) {
    sp.abscissa = kInf;
    sp.unstable = -1;
    sp.note =
        "advanced: the highest derivative carries the delay; infinitely many roots with "
        "arbitrarily large real part, unstable for every delay";
    return sp;
  }
  if (f.polynomial()) {
    Polynomial p = f.Q;
    if (!f.R.isZero()) p = p + f.R;  // h = 0
    QuasiPolynomial poly;
    poly.Q = p;
    collect(poly, polynomialRoots(p), kInf, o, false, sp);
    sp.resolved_radius = kInf;
    if (o.clusters) findClusters(poly, sp);
    sp.certified = rootsReproduce(p, sp.roots);
    if (!sp.certified) {
      sp.note =
          "the refined roots do not reproduce the polynomial's coefficients (a root refined onto "
          "another, or one failed): not every root was found";
    }
    summarize(sp);
    return sp;
  }
  if (sp.type == DelayType::Neutral) {
    sp.essential = std::log(f.neutralRatio()) / f.h;
    if (sp.essential >= 0.0) {
      sp.abscissa = sp.essential;
      sp.unstable = -1;
      sp.note = "neutral with |r_n/q_n| >= 1: a chain of infinitely many roots towards Re = " +
                std::to_string(sp.essential) + " 1/s (not strongly stable)";
      return sp;
    }
  }
  const double r0 = rootRadiusBound(f, 0.0);
  int N = o.nodes > 0 ? o.nodes : nodesFor(r0, f.h, o);
  for (int attempt = 0; attempt < 4; ++attempt) {
    sp.roots.clear();
    sp.clusters.clear();
    sp.unrefined.clear();
    sp.rejected = 0;
    sp.nodes = N;
    sp.resolved_radius = kResolvedPerNode * N / f.h;
    collect(f, generatorEigenvalues(f, N), sp.resolved_radius, o, true, sp);
    summarize(sp);
    if (sp.type == DelayType::Neutral) sp.abscissa = std::max(sp.abscissa, sp.essential);
    const double need =
        std::max(r0, std::isfinite(sp.abscissa) ? rootRadiusBound(f, sp.abscissa) : kInf);
    sp.certified = need <= sp.resolved_radius && !sp.roots.empty();
    if (sp.certified || o.nodes > 0 || N >= o.max_nodes) break;
    N = nodesFor(need, f.h, o);
    if (N <= sp.nodes) break;
  }
  if (!sp.certified) {
    sp.note = "not certified: the resolved disk (|lambda| < " + std::to_string(sp.resolved_radius) +
              " 1/s) does not cover every root that could lie right of the rightmost one found";
  }
  if (sp.type == DelayType::Neutral && sp.note.empty()) {
    sp.note =
        "neutral: a chain of infinitely many roots towards Re = " + std::to_string(sp.essential) +
        " 1/s; only the roots in the resolved disk are listed";
  }
  if (o.clusters) {
    findClusters(f, sp);
    const double essential = sp.abscissa;
    summarize(sp);
    if (sp.type == DelayType::Neutral) sp.abscissa = std::max(sp.abscissa, sp.essential);
    if (!std::isfinite(sp.abscissa)) sp.abscissa = essential;
  }
  return sp;
}

}  // namespace balance::sim
