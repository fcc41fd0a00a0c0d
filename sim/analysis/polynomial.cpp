#include "sim/analysis/polynomial.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "sim/analysis/eigenvalues.h"

namespace balance::sim {

Polynomial Polynomial::monomial(int k, double a) {
  std::vector<double> c(k + 1, 0.0);
  c[k] = a;
  return Polynomial(std::move(c));
}

void Polynomial::trim() {
  while (!c_.empty() && c_.back() == 0.0) c_.pop_back();
}

Polynomial Polynomial::operator+(const Polynomial& o) const {
  std::vector<double> c(std::max(c_.size(), o.c_.size()), 0.0);
  for (std::size_t i = 0; i < c.size(); ++i)
    c[i] = (*this)[static_cast<int>(i)] + o[static_cast<int>(i)];
  return Polynomial(std::move(c));
}

Polynomial Polynomial::operator-(const Polynomial& o) const {
  return *this + o * -1.0;
}

Polynomial Polynomial::operator*(const Polynomial& o) const {
  if (isZero() || o.isZero()) return {};
  std::vector<double> c(c_.size() + o.c_.size() - 1, 0.0);
  for (std::size_t i = 0; i < c_.size(); ++i) {
    for (std::size_t j = 0; j < o.c_.size(); ++j) c[i + j] += c_[i] * o.c_[j];
  }
  return Polynomial(std::move(c));
}

Polynomial Polynomial::operator*(double a) const {
  std::vector<double> c = c_;
  for (double& x : c) x *= a;
  return Polynomial(std::move(c));
}

Polynomial Polynomial::derivative(int order) const {
  std::vector<double> c = c_;
  for (int o = 0; o < order && !c.empty(); ++o) {
    std::vector<double> d(c.size() > 1 ? c.size() - 1 : 0);
    for (std::size_t k = 1; k < c.size(); ++k) d[k - 1] = static_cast<double>(k) * c[k];
    c = std::move(d);
  }
  return Polynomial(std::move(c));
}

Polynomial Polynomial::shiftDown(int k) const {
  if (k <= 0) return *this;
  if (static_cast<int>(c_.size()) <= k) return {};
  return Polynomial(std::vector<double>(c_.begin() + k, c_.end()));
}

int Polynomial::zeroMultiplicity(double rel_tol) const {
  double scale = 0.0;
  for (double x : c_) scale = std::max(scale, std::abs(x));
  int k = 0;
  while (k < static_cast<int>(c_.size()) && std::abs(c_[k]) <= rel_tol * scale) ++k;
  return k == static_cast<int>(c_.size()) ? 0 : k;
}

double Polynomial::operator()(double x) const {
  double r = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) r = r * x + *it;
  return r;
}

std::complex<double> Polynomial::operator()(std::complex<double> z) const {
  std::complex<double> r = 0.0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) r = r * z + *it;
  return r;
}

std::vector<std::complex<double>> Polynomial::roots() const {
  const int n = degree();
  if (n < 1) return {};
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) C(i, i - 1) = 1.0;
  for (int i = 0; i < n; ++i) C(i, n - 1) = -c_[i] / c_[n];
  const Eigen::VectorXcd ev = eigenvalues(C);
  return {ev.data(), ev.data() + n};
}

std::vector<double> Polynomial::realRoots(double imag_tol) const {
  std::vector<double> out;
  for (const auto& z : roots()) {
    if (std::abs(z.imag()) <= imag_tol * std::max(1.0, std::abs(z))) out.push_back(z.real());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace balance::sim
