#include "sim/analysis/characteristic.h"

#include <algorithm>

#include "sim/enum_names.h"

namespace balance::sim {

namespace {

using PolyMatrix = std::vector<std::vector<Polynomial>>;

Polynomial det(const PolyMatrix& A) {
  const std::size_t n = A.size();
  if (n == 0) return Polynomial{1.0};
  if (n == 1) return A[0][0];
  Polynomial d;
  for (std::size_t j = 0; j < n; ++j) {
    PolyMatrix minor;
    for (std::size_t i = 1; i < n; ++i) {
      std::vector<Polynomial> row;
      for (std::size_t k = 0; k < n; ++k) {
        if (k != j) row.push_back(A[i][k]);
      }
      minor.push_back(row);
    }
    const Polynomial term = A[0][j] * det(minor);
    d = (j % 2 == 0) ? d + term : d - term;
  }
  return d;
}

// adj(A)_ij = (-1)^(i+j) det(A without row j and column i).
PolyMatrix adjugate(const PolyMatrix& A) {
  const std::size_t n = A.size();
  PolyMatrix adj(n, std::vector<Polynomial>(n));
  if (n == 1) {
    adj[0][0] = Polynomial{1.0};
    return adj;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      PolyMatrix minor;
      for (std::size_t r = 0; r < n; ++r) {
        if (r == j) continue;
        std::vector<Polynomial> row;
        for (std::size_t c = 0; c < n; ++c) {
          if (c != i) row.push_back(A[r][c]);
        }
        minor.push_back(row);
      }
      const Polynomial m = det(minor);
      adj[i][j] = ((i + j) % 2 == 0) ? m : m * -1.0;
    }
  }
  return adj;
}

Polynomial entry(const LinearPlant& lin, int i, int j) {
  return Polynomial{lin.S0(i, j), 0.0, lin.M0(i, j)};
}

}  // namespace

std::complex<double> Characteristic::operator()(std::complex<double> lambda, const Gains& g,
                                                std::complex<double> E) const {
  return P0(lambda) + E * delayedPolynomial(g)(lambda);
}

Polynomial Characteristic::delayedPolynomial(const Gains& g) const {
  Polynomial c;
  for (const auto& t : terms) {
    const double k = (t.order == 0 ? g.P : g.D)[t.coordinate];
    if (k != 0.0) c = c + t.B * k;
  }
  return c;
}

Characteristic Characteristic::reduced(const std::vector<std::string>& active) const {
  Characteristic r;
  for (const auto& t : terms) {
    if (std::find(active.begin(), active.end(), t.gain) != active.end()) r.terms.push_back(t);
  }
  int k = P0.zeroMultiplicity();
  for (const auto& t : r.terms) k = std::min(k, t.B.isZero() ? k : t.B.zeroMultiplicity());
  r.P0 = P0.shiftDown(k);
  for (auto& t : r.terms) t.B = t.B.shiftDown(k);
  r.removed_zero_roots = removed_zero_roots + k;
  return r;
}

DelayType Characteristic::type(const Gains& g) const {
  const int n = P0.degree();
  const int m = delayedPolynomial(g).degree();
  if (m < n) return DelayType::Retarded;
  return m == n ? DelayType::Neutral : DelayType::Advanced;
}

Characteristic characteristic(const Plant& plant, Actuation a, const ServoSpec& servo) {
  const LinearPlant lin = plant.linearization();
  const int n = plant.dof();
  const int r = kinematicOrder(a);
  Characteristic ch;
  std::vector<Polynomial> W(n);  // B_g = W_coordinate * lambda^order
  if (r < 0) {
    PolyMatrix A(n, std::vector<Polynomial>(n));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) A[i][j] = entry(lin, i, j);
    }
    ch.P0 = det(A);
    const PolyMatrix adj = adjugate(A);
    for (int i = 0; i < n; ++i) {
      Polynomial w;
      for (int j = 0; j < n; ++j) w = w + adj[i][j] * lin.b[j];
      W[i] = w * -1.0;
    }
  } else {
    const int c = plant.drivenCoordinate();
    std::vector<int> f;
    for (int i = 0; i < n; ++i) {
      if (i != c) f.push_back(i);
    }
    PolyMatrix A(f.size(), std::vector<Polynomial>(f.size()));
    for (std::size_t i = 0; i < f.size(); ++i) {
      for (std::size_t j = 0; j < f.size(); ++j) A[i][j] = entry(lin, f[i], f[j]);
    }
    // lambda^r c = mv, or with the servo S(lambda) c = g mv.
    Polynomial S = Polynomial::monomial(r);
    double g = 1.0;
    if (servoActs(servo, a)) {
      const double wn = servo.wn;
      S = r == 0 ? Polynomial{wn * wn, 2.0 * wn, 1.0} : Polynomial{0.0, wn, 1.0};
      g = r == 0 ? wn * wn : wn;
    }
    ch.P0 = S * det(A);
    const PolyMatrix adj = adjugate(A);
    for (std::size_t i = 0; i < f.size(); ++i) {
      Polynomial w;
      for (std::size_t j = 0; j < f.size(); ++j) w = w + adj[i][j] * entry(lin, f[j], c);
      W[f[i]] = w * g;
    }
  }
  for (const auto& info : gainTable(plant, a)) {
    if (info.alias) continue;
    const Polynomial B =
        info.order == 0 ? W[info.coordinate] : W[info.coordinate] * Polynomial{0.0, 1.0};
    ch.terms.push_back({info.name, info.coordinate, info.order, B});
  }
  return ch;
}

std::string delayTypeName(DelayType t) {
  static constexpr std::string_view kNames[] = {"retarded", "neutral", "advanced"};
  return std::string(enumName(t, kNames));
}

}  // namespace balance::sim
