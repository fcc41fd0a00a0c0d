// balancelab analyze roots: the rightmost characteristic roots of a closed loop (or, under
// digital control, the multipliers of the sampled-data map).

#include <CLI/CLI.hpp>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "app/analyze_commands.h"
#include "app/cli_util.h"
#include "app/subcommand.h"
#include "sim/analysis/argument_count.h"
#include "sim/analysis/sampled_map.h"
#include "sim/analysis/spectrum.h"
#include "sim/analysis/state_space.h"

namespace balance::app {

namespace {

struct RootsArgs {
  TrialOptions trial;
  std::string count = "6";
  std::string nodes = "0";
  bool json = false;
};

nlohmann::ordered_json gainsJson(const AnalysisModel& m) {
  nlohmann::ordered_json g = nlohmann::ordered_json::object();
  for (const auto& [name, value] : sim::listGains(*m.plant, m.actuation, m.gains)) g[name] = value;
  return g;
}

int digital(const RootsArgs& a, const AnalysisModel& m) {
  sim::StateSpace ss = sim::stateSpace(*m.plant, m.actuation, m.servo);
  Eigen::RowVectorXd K = sim::feedbackRow(ss, *m.plant, m.gains);
  const int dropped = sim::dropUnobserved(ss, K);
  const sim::SampledMap map = sim::sampledMap(ss, K, m.sampling->period, m.sampling->delay_steps);
  const sim::Multipliers mu = sim::multipliers(map.G);
  int outside = 0;
  for (const auto& z : mu.z) outside += std::abs(z) > 1.0;
  nlohmann::ordered_json j;
  j["model"] = m.label;
  if (!servoLabel(m, true).empty()) j["servo"] = servoLabel(m, true);
  j["control"] = "digital";
  j["sampling_period_s"] = m.sampling->period;
  j["delay_periods"] = m.sampling->delay_steps;
  j["gains"] = gainsJson(m);
  j["map_size"] = map.G.rows();
  j["dropped_unobserved"] = dropped;
  j["spectral_radius"] = mu.radius;
  j["stable"] = mu.radius < 1.0;
  j["multipliers_outside_unit_circle"] = outside;
  const std::size_t count = std::min<std::size_t>(parseCount(a.count, "--count"), mu.z.size());
  j["multipliers"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < count; ++i) {
    j["multipliers"].push_back(
        {{"re", mu.z[i].real()}, {"im", mu.z[i].imag()}, {"abs", std::abs(mu.z[i])}});
  }
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  if (const std::string sl = servoLine(m, true); !sl.empty()) std::cout << sl << '\n';
  std::cout << m.label << ", digital control: T = " << m.sampling->period << " s, delay "
            << m.sampling->delay_steps << " period(s), map of size " << map.G.rows()
            << " (paper 003 eq. 16-18)\n";
  std::cout << "largest multipliers:            re              im             |z|\n";
  for (std::size_t i = 0; i < count; ++i) {
    std::printf("  %3zu  %16.10g %+15.10g %15.10g\n", i + 1, mu.z[i].real(), mu.z[i].imag(),
                std::abs(mu.z[i]));
  }
  std::cout << "spectral radius " << formatNumber(mu.radius, 10) << ": "
            << (mu.radius < 1.0 ? "stable" : "unstable") << " (" << outside
            << " outside the unit circle)\n";
  if (dropped > 0) {
    std::cout << dropped
              << " state component(s) read by no gain set aside (multiplier 1: they drift)\n";
  }
  return 0;
}

// An advanced loop, or a neutral one whose chain of roots lies on or right of the imaginary
// axis, has no finite set of rightmost roots (infinitely many roots go to Re = +inf, or
// accumulate at Re >= 0): asking for them is an input error, answered with what the equation
// is and which gains make it so. A strongly stable neutral loop (chain at Re < 0) is analysed.
std::string gainsOfDegree(const AnalysisModel& m, const sim::Characteristic& ch, bool above) {
  std::string out;
  for (const auto& t : ch.terms) {
    const int d = t.B.degree(), n = ch.P0.degree();
    if (above ? d <= n : d != n) continue;
    for (const auto& [name, value] : sim::listGains(*m.plant, m.actuation, m.gains)) {
      if (name == t.gain && value != 0.0) out += (out.empty() ? "" : ", ") + name;
    }
  }
  return out;
}

void rejectNonRetarded(const AnalysisModel& m, const sim::Characteristic& ch,
                       const sim::Spectrum& sp) {
  if (sp.type == sim::DelayType::Advanced) {
    const std::string g = gainsOfDegree(m, ch, true);
    throw UsageError(
        "--gains",
        m.label + " is advanced with " + (g.empty() ? "these gains" : g + " != 0") +
            " (the delay acts beyond the highest derivative): infinitely many roots with "
            "arbitrarily large real part, no rightmost roots; set them to 0");
  }
  if (sp.type == sim::DelayType::Neutral && sp.essential >= 0.0) {
    const std::string g = gainsOfDegree(m, ch, false);
    throw UsageError(
        "--gains",
        m.label + " is neutral with " + (g.empty() ? "these gains" : g + " != 0") +
            " (the delay acts on the highest derivative): infinitely many roots accumulate at "
            "Re = " +
            formatNumber(sp.essential, 6) +
            " 1/s >= 0, so rightmost roots are not defined; set them to 0");
  }
}

int runRoots(const RootsArgs& a) {
  const AnalysisModel m = buildAnalysisModel(a.trial);
  if (m.sampling) return digital(a, m);
  const auto active = activeGainNames(m, m.gains, {});
  const sim::Characteristic ch = m.characteristic.reduced(active);
  const sim::QuasiPolynomial f = sim::closedLoop(ch, m.gains, m.delay);
  sim::SpectrumOptions so;
  so.nodes = static_cast<int>(parseCount(a.nodes, "--nodes"));
  const sim::Spectrum sp = sim::rightmostRoots(f, so);
  rejectNonRetarded(m, ch, sp);
  const sim::ArgumentCount ac = sim::countRootsRightOf(f, 0.0);
  const std::size_t count = std::min<std::size_t>(parseCount(a.count, "--count"), sp.roots.size());

  nlohmann::ordered_json j;
  j["model"] = m.label;
  if (!servoLabel(m, true).empty()) j["servo"] = servoLabel(m, true);
  j["control"] = "analogue";
  j["delay"] = delayDescription(m);
  j["gains"] = gainsJson(m);
  j["type"] = sim::delayTypeName(sp.type);
  j["removed_zero_roots"] = ch.removed_zero_roots;
  j["abscissa"] = sp.abscissa;
  // Stable only if the spectrum and the argument principle agree.
  const bool counted = ac.valid && !ac.on_line;
  double unrefined_re = -std::numeric_limits<double>::infinity();
  for (const auto& u : sp.unrefined) unrefined_re = std::max(unrefined_re, u.lambda.real());
  // An eigenvalue that failed refinement stands for a root we could not place; it leaves the
  // verdict alone only when it lies left of the rightmost root found (the discretization
  // places roots to 1e-3 in the resolved disk) and the argument principle confirms the count.
  // The hand servo's poles near -wn give such far-left spurious eigenvalues.
  const bool rejected_far_left = sp.rejected > 0 && unrefined_re < sp.abscissa - 1.0;
  const bool agree = counted && ac.right == sp.unstable && (sp.rejected == 0 || rejected_far_left);
  const std::string verdict = !agree                               ? "undetermined"
                              : sp.unstable > 0                    ? "unstable"
                              : sp.on_axis || !(sp.abscissa < 0.0) ? "marginal"
                              : unrefined_re >= 0.0                ? "undetermined"
                                                                   : "stable";
  j["stable"] = verdict == "stable";
  j["verdict"] = verdict;
  j["unstable"] = sp.unstable;
  j["unstable_argument_principle"] =
      ac.valid && !ac.on_line ? nlohmann::ordered_json(ac.right) : nlohmann::ordered_json();
  j["certified"] = sp.certified;
  j["nodes"] = sp.nodes;
  j["resolved_radius"] = sp.resolved_radius;
  j["rejected"] = sp.rejected;
  if (sp.type == sim::DelayType::Neutral) j["essential_spectrum_re"] = sp.essential;
  j["roots"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < count; ++i) {
    const auto& r = sp.roots[i];
    j["roots"].push_back({{"re", r.lambda.real()},
                          {"im", r.lambda.imag()},
                          {"residual", r.residual},
                          {"cluster", r.cluster}});
  }
  j["clusters"] = nlohmann::ordered_json::array();
  for (const auto& c : sp.clusters) {
    j["clusters"].push_back({{"re", c.center.real()},
                             {"im", c.center.imag()},
                             {"radius", c.radius},
                             {"count", c.count},
                             {"verified", c.verified}});
  }
  j["unrefined"] = nlohmann::ordered_json::array();
  for (const auto& u : sp.unrefined)
    j["unrefined"].push_back(
        {{"re", u.lambda.real()}, {"im", u.lambda.imag()}, {"residual", u.residual}});
  j["note"] = sp.note;
  if (a.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  if (const std::string sl = servoLine(m, true); !sl.empty()) std::cout << sl << '\n';
  std::cout << m.label << ", " << delayDescription(m) << ": " << sim::delayTypeName(sp.type)
            << '\n';
  std::cout << "rightmost roots (1/s):          re              im    residual\n";
  for (std::size_t i = 0; i < count; ++i) {
    const auto& r = sp.roots[i];
    std::printf("  %3zu  %16.10g %+15.10g %11.2e%s\n", i + 1, r.lambda.real(), r.lambda.imag(),
                r.residual,
                r.cluster > 0 ? ("   cluster " + std::to_string(r.cluster)).c_str() : "");
  }
  for (std::size_t i = 0; i < sp.clusters.size(); ++i) {
    const auto& c = sp.clusters[i];
    std::cout << "cluster " << i + 1 << ": " << c.count << " roots within "
              << formatNumber(c.radius, 3) << " of " << formatNumber(c.center.real(), 10)
              << (c.center.imag() != 0.0 ? " + " + formatNumber(c.center.imag(), 6) + "i" : "")
              << (c.verified ? " (winding number)" : " (NOT verified)")
              << " - a multiple root split by rounding\n";
  }
  std::cout << "spectral abscissa " << formatNumber(sp.abscissa, 10) << " 1/s: " << verdict
            << "; unstable roots "
            << (sp.unstable < 0 ? std::string("infinitely many") : std::to_string(sp.unstable))
            << " (argument principle: "
            << (ac.valid && !ac.on_line
                    ? (ac.right < 0 ? std::string("infinitely many") : std::to_string(ac.right))
                    : std::string("undefined, a root on the axis"))
            << ")\n";
  if (sp.nodes > 0) {
    std::cout << "Chebyshev nodes " << sp.nodes << ", roots resolved for |lambda| < "
              << formatNumber(sp.resolved_radius, 4) << " 1/s"
              << (sp.certified ? ", certified" : ", NOT certified") << '\n';
  }
  if (sp.rejected > 0) {
    std::cout << sp.rejected << " eigenvalue(s) failed refinement and are not listed as roots"
              << (rejected_far_left ? " (all with Re <= " + formatNumber(unrefined_re, 4) +
                                          " 1/s, left of the rightmost root: the verdict stands)\n"
                                    : ": the verdict is undetermined\n");
  }
  if (counted && ac.right != sp.unstable) {
    std::cout << "the argument principle counts " << ac.right << " unstable root(s), the spectrum "
              << sp.unstable << ": the verdict is undetermined\n";
  }
  if (ch.removed_zero_roots > 0) {
    std::cout << ch.removed_zero_roots
              << " root(s) at lambda = 0 set aside: coordinates with no gain drift\n";
  }
  if (!sp.note.empty()) std::cout << "note: " << sp.note << '\n';
  return 0;
}

}  // namespace

void addAnalyzeRoots(CLI::App& analyze, int& exit_code) {
  auto [cmd, args] =
      addSubcommand(analyze, exit_code, runRoots, "roots",
                    "Rightmost characteristic roots (re, im, residual) of the closed loop");
  addModelOptions(*cmd, args->trial, {});
  cmd->add_option("--count", args->count, "number of roots listed")->capture_default_str();
  cmd->add_option("--nodes", args->nodes, "Chebyshev nodes (0 = chosen from the root bounds)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object");
}

}  // namespace balance::app
