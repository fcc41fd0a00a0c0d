#include "sim/analysis/critical_delay.h"

#include <cmath>

namespace balance::sim {

namespace {

LoopDelay delayAt(const CriticalDelaySpec& s, double tau) {
  return LoopDelay{s.kernel, tau, s.dead_time};
}

// The design's root at tau, if the design exists and is dominant there.
std::optional<double> designRoot(const Characteristic& ch, const CriticalDelaySpec& s, double tau) {
  const auto d = maximalMultiplicityDesign(ch, delayAt(s, tau));
  if (!d) return std::nullopt;
  return d->s;
}

}  // namespace

CriticalDelay criticalDelay(const Characteristic& ch, const CriticalDelaySpec& s) {
  CriticalDelay out;
  std::vector<double> taus;
  for (int i = 0; i < s.scan_points; ++i) {
    taus.push_back(s.tau_min *
                   std::pow(s.tau_max / s.tau_min, static_cast<double>(i) / (s.scan_points - 1)));
  }
  // Structured: the design exists along the scan (its dominance is checked where it is
  // stable, and required just below tau_crit, where the claim rests on it).
  bool structured = multipleRootObstacle(ch).empty();
  std::vector<double> best(taus.size());
  std::vector<bool> verified(taus.size(), false);
  for (std::size_t i = 0; i < taus.size() && structured; ++i) {
    const auto d = maximalMultiplicityDesign(ch, delayAt(s, taus[i]));
    if (!d) {
      structured = false;
      break;
    }
    best[i] = d->s;
    if (d->s < 0.0) verified[i] = designIsDominant(ch, delayAt(s, taus[i]), *d);
  }
  const auto search = [&](double tau) { return bestStability(ch, delayAt(s, tau), s.search); };
  if (!structured) {
    for (std::size_t i = 0; i < taus.size(); ++i) best[i] = search(taus[i]).abscissa;
  }
  const auto fillScan = [&] {
    out.scan.clear();
    for (std::size_t i = 0; i < taus.size(); ++i)
      out.scan.push_back({taus[i], best[i], verified[i]});
  };
  fillScan();

  std::size_t first_bad = taus.size();
  for (std::size_t i = 0; i < taus.size(); ++i) {
    if (!(best[i] < 0.0)) {
      first_bad = i;
      break;
    }
  }
  if (first_bad == taus.size()) {
    out.verdict = DelayVerdict::AlwaysStable;
    out.method = structured ? Method::MaximalMultiplicity : Method::NumericalSearch;
    out.note =
        "a stable gain set exists at every scanned delay up to " + std::to_string(s.tau_max) + " s";
    return out;
  }
  if (first_bad == 0) {
    out.verdict = DelayVerdict::NeverStable;
    out.method = structured ? Method::MaximalMultiplicity : Method::NumericalSearch;
    out.note =
        "no stable gain set found at any scanned delay down to " + std::to_string(s.tau_min) + " s";
    return out;
  }
  out.verdict = DelayVerdict::Critical;
  const auto bisect = [&](bool by_design) {
    double lo = taus[first_bad - 1], hi = taus[first_bad];
    const int iterations = by_design ? 200 : 12;
    for (int it = 0; it < iterations && hi - lo > 1e-13 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      const bool ok = by_design ? [&] {
        const auto r = designRoot(ch, s, mid);
        return r && *r < 0.0;
      }() : search(mid).abscissa < 0.0;
      (ok ? lo : hi) = mid;
    }
    return by_design ? 0.5 * (lo + hi) : lo;
  };
  if (structured) {
    out.tau_crit = bisect(true);
    // Just below tau_crit the design must be dominant and counted stable.
    bool ok = false;
    for (double margin : {1e-3, 1e-2, 0.05, 0.1, 0.2, 0.5}) {
      const BestStability b = bestStability(ch, delayAt(s, out.tau_crit * (1 - margin)), s.search);
      if (b.method == Method::MaximalMultiplicity && b.dominant && b.abscissa < 0.0 &&
          b.unstable == 0) {
        out.below = b;
        out.below_margin = margin;
        ok = true;
        break;
      }
    }
    if (!ok) {
      structured = false;  // fall back: the design's claim could not be verified
      for (std::size_t i = 0; i < taus.size(); ++i) {
        best[i] = search(taus[i]).abscissa;
        verified[i] = false;
      }
      fillScan();
    }
  }
  if (!structured) {
    out.tau_crit = bisect(false);
    out.below = search(out.tau_crit);
    out.below_margin = 0.0;
  }
  out.method = structured ? Method::MaximalMultiplicity : Method::NumericalSearch;
  SearchOptions local = s.search;  // above tau_crit: a local search around the design suffices
  local.random_starts = std::min(local.random_starts, 4);
  out.above = bestStability(ch, delayAt(s, out.tau_crit * (1 + 1e-3)), local, true);
  if (structured) {
    out.note =
        "the maximal-multiplicity root reaches 0 at tau_crit; verified dominant and stable "
        "(argument "
        "principle) just below it; above it a numerical search from it found nothing stable";
    if (out.above.abscissa < 0.0)
      out.note = "verification FAILED: a stable gain set was found above tau_crit";
  } else {
    out.note =
        "numerical search: a stable gain set was found below tau_crit; a lower bound on the true "
        "critical delay";
  }
  return out;
}

}  // namespace balance::sim
