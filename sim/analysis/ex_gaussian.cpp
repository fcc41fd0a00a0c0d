#include "sim/analysis/ex_gaussian.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/analysis/gain_search.h"

namespace balance::sim {

namespace {

// log Phi(z), accurate in the far lower tail (where erfc underflows).
double logPhi(double z) {
  if (z > -30.0) return std::log(0.5 * std::erfc(-z / std::numbers::sqrt2));
  // Mills ratio: Phi(z) ~ phi(z) / |z| (1 - 1/z^2 + 3/z^4).
  const double z2 = z * z;
  return -0.5 * z2 - std::log(-z) - 0.5 * std::log(2.0 * std::numbers::pi) +
         std::log1p(-1.0 / z2 + 3.0 / (z2 * z2));
}

}  // namespace

double exGaussianLogPdf(double x, double mu, double sigma, double tau) {
  const double z = (x - mu) / sigma - sigma / tau;
  return -std::log(tau) + (mu - x) / tau + sigma * sigma / (2.0 * tau * tau) + logPhi(z);
}

double exGaussianLogLikelihood(const std::vector<double>& x, double mu, double sigma, double tau) {
  double s = 0.0;
  for (double v : x) s += exGaussianLogPdf(v, mu, sigma, tau);
  return s;
}

ExGaussianFit fitExGaussian(const std::vector<double>& x) {
  ExGaussianFit f;
  const auto n = static_cast<double>(x.size());
  if (x.size() < 3) return f;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  double m2 = 0.0, m3 = 0.0;
  for (double v : x) m2 += (v - mean) * (v - mean), m3 += std::pow(v - mean, 3);
  m2 /= n;
  m3 /= n;
  if (!(m2 > 0.0)) return f;
  const double sd = std::sqrt(m2);
  // Moments: m3 = 2 tau^3; keep tau within [0.1, 0.9] sd so sigma^2 = var - tau^2 > 0.
  const double tau0 = std::clamp(std::cbrt(std::max(m3, 0.0) / 2.0), 0.1 * sd, 0.9 * sd);
  const double sigma0 = std::sqrt(m2 - tau0 * tau0);
  // Search coordinates: mu in units of the SD, log sigma, log tau.
  const std::vector<double> x0 = {(mean - tau0) / sd, std::log(sigma0), std::log(tau0)};
  const Objective nll = [&](const std::vector<double>& p) {
    const double l = exGaussianLogLikelihood(x, p[0] * sd, std::exp(p[1]), std::exp(p[2]));
    return std::isfinite(l) ? -l : 1e300;
  };
  SearchResult r = nelderMead(nll, x0, 0.2, 2000);
  r = nelderMead(nll, r.x, 0.05, 2000);
  f.mu = r.x[0] * sd;
  f.sigma = std::exp(r.x[1]);
  f.tau = std::exp(r.x[2]);
  f.log_likelihood = -r.value;
  f.ok = std::isfinite(f.log_likelihood);
  return f;
}

RtSummary summarizeRt(std::vector<double> x) {
  RtSummary s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) return s;
  std::sort(x.begin(), x.end());
  const std::size_t h = x.size() / 2;
  s.median = x.size() % 2 == 1 ? x[h] : 0.5 * (x[h - 1] + x[h]);
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  if (x.size() > 1) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
  }
  s.fit = fitExGaussian(x);
  return s;
}

}  // namespace balance::sim
