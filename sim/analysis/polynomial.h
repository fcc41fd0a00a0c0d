#pragma once
// Real polynomials in lambda, just enough algebra for characteristic functions:
// sums, products, derivatives, evaluation at complex points, and real roots.

#include <complex>
#include <initializer_list>
#include <vector>

namespace balance::sim {

class Polynomial {
 public:
  Polynomial() = default;
  // Coefficients from the constant term up: c[k] multiplies lambda^k.
  Polynomial(std::initializer_list<double> c) : c_(c) { trim(); }
  explicit Polynomial(std::vector<double> c) : c_(std::move(c)) { trim(); }
  static Polynomial monomial(int k, double a = 1.0);

  int degree() const { return static_cast<int>(c_.size()) - 1; }  // -1 for zero
  bool isZero() const { return c_.empty(); }
  double operator[](int k) const { return k >= 0 && k < static_cast<int>(c_.size()) ? c_[k] : 0.0; }
  const std::vector<double>& coefficients() const { return c_; }

  Polynomial operator+(const Polynomial& o) const;
  Polynomial operator-(const Polynomial& o) const;
  Polynomial operator*(const Polynomial& o) const;
  Polynomial operator*(double a) const;
  Polynomial derivative(int order = 1) const;
  // Divides out lambda^k (requires the k lowest coefficients to be zero).
  Polynomial shiftDown(int k) const;
  // Largest k with lambda^k dividing the polynomial (relative tolerance on coefficients).
  int zeroMultiplicity(double rel_tol = 1e-12) const;

  double operator()(double x) const;
  std::complex<double> operator()(std::complex<double> z) const;

  // All roots (companion matrix eigenvalues), and the real ones among them.
  std::vector<std::complex<double>> roots() const;
  std::vector<double> realRoots(double imag_tol = 1e-9) const;

 private:
  void trim();
  std::vector<double> c_;
};

}  // namespace balance::sim
