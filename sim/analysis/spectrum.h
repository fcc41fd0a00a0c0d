#pragma once
// Rightmost characteristic roots of a closed loop, by a spectral discretization of the
// delay equation, each root Newton-refined on the exact characteristic function.
//
// Method (Breda, Maset, Vermiglio, SIAM J. Sci. Comput. 27 (2005) 482): the quasi-polynomial
// Delta = Q + e^(-lambda h) R (sim/analysis/quasi_polynomial.h) is the characteristic
// function of the scalar delay equation Q(d/dt) y(t) + R(d/dt) y(t - h) = 0, written in
// first-order (companion) form x' = A0 x(t) + A1 x(t - h) [+ N x'(t - h) if neutral]. Its
// infinitesimal generator acts on functions on [-h, 0]; collocating it at the N + 1
// Chebyshev points theta_j = h (cos(j pi / N) - 1) / 2 gives a matrix whose eigenvalues
// converge spectrally to the characteristic roots nearest the origin (measured here: roots
// with |lambda| h < 0.75 N come out to 1e-3 or better, enough for Newton to converge to
// them). Each eigenvalue in that disk is then refined by Newton's (or, near a multiple root,
// Schroeder's) iteration on the exact Delta and accepted only if its residual |Delta| /
// (size of Delta's terms) is below a tolerance; the others are counted as rejected, never
// used.
//
// Completeness: every root with Re lambda >= sigma lies in the disk |lambda| < r(sigma),
// where |Q| > e^(-sigma h) |R| outside it (coefficient bounds). The node count is chosen so
// the resolved disk covers r(0) (so every unstable root is found) and r(abscissa) (so
// nothing lies right of the reported rightmost root); the result says whether it did
// (`certified`). The argument principle (sim/analysis/argument_count.h) checks the count
// independently of the discretization.
//
// A polynomial Delta (no delay left, e.g. a gamma kernel alone) is solved exactly by a
// scaled companion matrix. An advanced Delta is not analysed: it has infinitely many roots
// with arbitrarily large real part. A neutral one has a chain of roots towards
// Re lambda = ln(|r_n / q_n|) / h: if that is >= 0 there are infinitely many unstable roots.

#include <complex>
#include <string>
#include <vector>

#include "sim/analysis/quasi_polynomial.h"

namespace balance::sim {

struct CharacteristicRoot {
  std::complex<double> lambda;  // 1/s
  double residual = 0.0;        // |Delta(lambda)| / scale(lambda) after refinement
  int cluster = 0;              // > 0: member of a cluster (a multiple root), see Spectrum
};

// Roots lying together within `radius` of `center`: an (approximately) multiple root. A root
// of multiplicity k splits by rounding into k roots at distance ~ eps^(1/k); their mean is
// better (the eps^(1/k) terms cancel, ~ eps^(2/k) remain). `count` is the winding number of
// Delta on the circle (the argument principle).
struct RootCluster {
  std::complex<double> center;
  double radius = 0.0;
  int count = 0;  // roots inside the circle (winding number of Delta)
  bool verified = false;
  bool merged = false;  // more roots had been refined into it than it holds: `count` copies of
                        // the centre replace them
};

struct SpectrumOptions {
  int nodes = 0;  // Chebyshev nodes N; 0 = chosen from the bounds (see above)
  int max_nodes = 200;
  double residual_tol = 1e-9;
  bool clusters = true;  // detect and verify multiple roots (costs a few evaluations)
};

struct Spectrum {
  DelayType type = DelayType::Retarded;
  // Refined roots, rightmost first (a complex pair: Im > 0 first). Only roots in the resolved
  // disk are listed; further left ones are not claimed.
  std::vector<CharacteristicRoot> roots;
  std::vector<RootCluster> clusters;
  double abscissa = 0.0;         // 1/s, max Re over the roots (neutral: at least the chain's)
  int unstable = 0;              // roots with Re > 0 (with multiplicity); -1: infinitely many
  bool on_axis = false;          // a root within 1e-9 (1 + |lambda|) of the imaginary axis
  bool certified = false;        // the resolved disk covers r(0) and r(abscissa)
  int nodes = 0;                 // Chebyshev nodes used (0: polynomial, solved exactly)
  double resolved_radius = 0.0;  // 1/s
  int rejected = 0;              // eigenvalues in the disk whose refinement failed
  std::vector<CharacteristicRoot> unrefined;  // those eigenvalues (Im >= 0), with the residual
                                              // their refinement reached: not roots, reported
  double essential = 0.0;                     // neutral: ln(ratio) / h, the chain's asymptote (1/s)
  std::string note;                           // why the analysis stopped or what to beware of
};

Spectrum rightmostRoots(const QuasiPolynomial& f, const SpectrumOptions& o = {});

// Radius r such that every root with Re lambda >= sigma satisfies |lambda| < r (infinity
// for a neutral function with e^(-sigma h) |r_n/q_n| >= 1, or an advanced one).
double rootRadiusBound(const QuasiPolynomial& f, double sigma);

// Number of roots inside the circle |lambda - center| = radius (winding number of Delta),
// or -1 if Delta comes too close to zero on the circle to tell.
int rootsInCircle(const QuasiPolynomial& f, std::complex<double> center, double radius);

// Newton's iteration (Schroeder's near a multiple root) from z0 on the exact Delta.
CharacteristicRoot refineRoot(const QuasiPolynomial& f, std::complex<double> z0);

}  // namespace balance::sim
