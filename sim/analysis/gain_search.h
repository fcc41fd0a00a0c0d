#pragma once
// Numerical minimization over gains where no structure gives the answer: multi-start
// Nelder-Mead (Lagarias et al., SIAM J. Optim. 9 (1998) 112) on a black-box objective such as
// the spectral abscissa. The spectral abscissa is continuous but not smooth (it kinks where
// two roots tie for the rightmost), which Nelder-Mead tolerates; near a root of high
// multiplicity the stable set becomes a thin needle that any local method can miss, so the
// result is a value FOUND, an upper bound on the optimum, never a proof of its absence.
//
// Deterministic: the random starts come from a seeded generator (sim/rng.h), each start is
// one independent run, and the best is chosen by value then by start index, so the result
// does not depend on the thread count.

#include <cstdint>
#include <functional>
#include <vector>

namespace balance::sim {

using Objective = std::function<double(const std::vector<double>&)>;

struct SearchOptions {
  int random_starts = 16;  // besides the given seeds
  double spread = 2.0;     // standard deviation of the random starts (search coordinates)
  double step = 0.25;      // initial simplex size (search coordinates)
  int evaluations = 400;   // per start
  std::uint64_t seed = 1;
  int threads = 1;
};

struct SearchResult {
  std::vector<double> x;
  double value = 0.0;
  int evaluations = 0;  // total over all starts
  int best_start = -1;  // index into seeds, then the random starts
};

SearchResult nelderMead(const Objective& f, std::vector<double> x0, double step,
                        int max_evaluations);

SearchResult multiStart(const Objective& f, const std::vector<std::vector<double>>& seeds, int dim,
                        const SearchOptions& o);

}  // namespace balance::sim
