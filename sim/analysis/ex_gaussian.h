#pragma once
// Reaction-time summaries: median, mean, SD, and the ex-Gaussian (the convolution of a normal
// N(mu, sigma^2) and an exponential of mean tau, Ratcliff 1979) fitted by maximum likelihood.
//
// Density: f(x) = (1/tau) exp((mu - x)/tau + sigma^2/(2 tau^2)) Phi((x - mu)/sigma - sigma/tau).
// The fit starts at the method-of-moments estimate (tau from the skewness, sigma^2 = var -
// tau^2, mu = mean - tau) and maximizes the log-likelihood with Nelder-Mead
// (sim/analysis/gain_search.h) over (mu, log sigma, log tau), restarted once from its
// optimum. tests/sim/analysis/ex_gaussian_test.cpp checks it on seeded samples.

#include <vector>

namespace balance::sim {

double exGaussianLogPdf(double x, double mu, double sigma, double tau);
double exGaussianLogLikelihood(const std::vector<double>& x, double mu, double sigma, double tau);

struct ExGaussianFit {
  bool ok = false;                    // needs >= 3 values with spread
  double mu = 0, sigma = 0, tau = 0;  // s
  double log_likelihood = 0;
};
ExGaussianFit fitExGaussian(const std::vector<double>& x);

struct RtSummary {
  int n = 0;
  double median = 0, mean = 0, sd = 0;  // s; SD divides by n - 1
  ExGaussianFit fit;
};
RtSummary summarizeRt(std::vector<double> x);

}  // namespace balance::sim
