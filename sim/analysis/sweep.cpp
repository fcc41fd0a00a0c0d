#include "sim/analysis/sweep.h"

#include <cmath>

#include "sim/analysis/sampled_map.h"
#include "sim/enum_names.h"
#include "sim/input_path.h"
#include "sim/parallel.h"
#include "sim/spec_error.h"

namespace balance::sim {

std::string sweepClassName(SweepClass c) {
  static constexpr std::string_view kNames[] = {"rest", "bounded", "transient", "falls"};
  return std::string(enumName(c, kNames));
}

namespace {

struct Prepared {
  StateSpace ss;
  Eigen::MatrixXd Phi;
  Eigen::VectorXd Gamma, PJ;
  std::vector<int> watched;  // state-space components whose size decides "rest"
};

Prepared prepare(const Plant& plant, Actuation a, const Gains& pattern, double T) {
  Prepared p;
  p.ss = stateSpace(plant, a);
  const SampledMap m = sampledMap(p.ss, Eigen::RowVectorXd::Zero(p.ss.size()), T, 0);
  p.Phi = m.Phi;
  p.Gamma = m.Gamma;
  p.PJ = p.ss.jumps() ? Eigen::VectorXd(m.Phi * p.ss.J) : Eigen::VectorXd::Zero(p.ss.size());
  const int n = plant.dof();
  for (int j = 0; j < p.ss.size(); ++j) {
    const int i = p.ss.plant_state[j];
    if ((i < n && pattern.P[i] != 0.0) || (i >= n && pattern.D[i - n] != 0.0))
      p.watched.push_back(j);
  }
  return p;
}

SampledRun simulate(const Prepared& pr, const Plant& plant, const Eigen::RowVectorXd& K,
                    const SampledRunSpec& s) {
  const int n = pr.ss.size();
  const int d = s.delay_steps;
  ActuatorSpec act;
  act.quantum = s.quantum;
  act.saturation = s.saturation;
  Eigen::VectorXd x(n);
  for (int j = 0; j < n; ++j) x[j] = s.initial[pr.ss.plant_state[j]];
  // The initial (pre-trial) held input: the driven coordinate's state, or 0.
  double prev = 0.0;
  if (pr.ss.order == 0) prev = s.initial[pr.ss.driven];
  if (pr.ss.order == 1) prev = s.initial[plant.dof() + pr.ss.driven];
  // Inputs already decided: v_0 .. v_{d-1} come from the constant history x_0.
  std::vector<double> queue(static_cast<std::size_t>(std::max(d, 1)),
                            quantizeSaturate(act, K.dot(x)));
  std::size_t head = 0;
  double initial_size = 0.0;
  for (int j : pr.watched) initial_size = std::max(initial_size, std::abs(x[j]));
  const auto steps = static_cast<long>(std::llround(s.duration / s.period));
  const long tail_from = steps - std::max<long>(1, steps / 10);
  SampledRun r;
  for (long i = 0; i < steps; ++i) {
    double v;
    if (d == 0) {
      v = quantizeSaturate(act, K.dot(x));
    } else {
      v = queue[head];
      queue[head] = quantizeSaturate(act, K.dot(x));  // v_{i+d}, from x_i
      head = (head + 1) % queue.size();
    }
    x = pr.Phi * x + pr.Gamma * v + pr.PJ * (v - prev);
    prev = v;
    const State st = plantStateOf(pr.ss, plant, x, v);
    if (plant.failure(st) != nullptr) {
      r.fell = true;
      r.fall_time = (i + 1) * s.period;
      break;
    }
    if (i >= tail_from) {
      for (int j : pr.watched) r.final_amplitude = std::max(r.final_amplitude, std::abs(x[j]));
    }
  }
  if (!r.fell)
    r.cls = r.final_amplitude <= s.rest_fraction * initial_size ? SweepClass::Rest
                                                                : SweepClass::Bounded;
  return r;
}

SampledRun run(const Prepared& pr, const Plant& plant, const Eigen::RowVectorXd& K,
               const SampledRunSpec& s) {
  SampledRun r = simulate(pr, plant, K, s);
  if (!r.fell) return r;
  SampledRunSpec linear = s;
  linear.quantum = 0.0;
  linear.saturation = std::numeric_limits<double>::infinity();
  const bool nonlinear = s.quantum > 0.0 || std::isfinite(s.saturation);
  const SampledRun lin = nonlinear ? simulate(pr, plant, K, linear) : r;
  r.linear_fall_time = lin.fall_time;
  const bool later = !lin.fell || r.fall_time > 2.0 * lin.fall_time;
  r.cls = r.fall_time > s.transient_after && later ? SweepClass::Transient : SweepClass::Falls;
  return r;
}

void check(const SampledRunSpec& s, const Plant& plant) {
  if (!(s.period > 0.0) || s.delay_steps < 0)
    throw SpecError("sweep: sampling period must be > 0, delay >= 0 periods");
  if (!(s.duration > 0.0)) throw SpecError("sweep: duration must be > 0 s");
  if (s.initial.size() != plant.stateSize())
    throw SpecError("sweep: the initial state has the wrong size");
}

}  // namespace

SampledRun runSampled(const Plant& plant, Actuation a, const Gains& g, const SampledRunSpec& s) {
  check(s, plant);
  const Prepared pr = prepare(plant, a, g, s.period);
  return run(pr, plant, feedbackRow(pr.ss, plant, g), s);
}

SweepResult sweep(const SweepSpec& s) {
  if (s.plant == nullptr) throw SpecError("sweep: no plant");
  check(s.run, *s.plant);
  if (s.x.n < 1 || s.y.n < 1) throw SpecError("sweep: at least one grid point per axis");
  Gains pattern = s.fixed;
  gainRef(pattern, s.x.gain) = 1.0;
  gainRef(pattern, s.y.gain) = 1.0;
  const Prepared pr = prepare(*s.plant, s.actuation, pattern, s.run.period);
  // The linear map's spectral radius (without the components nothing reads).
  StateSpace reduced = pr.ss;
  Eigen::RowVectorXd Kp = feedbackRow(reduced, *s.plant, pattern);
  dropUnobserved(reduced, Kp);

  SweepResult r;
  r.x_n = s.x.n;
  r.y_n = s.y.n;
  r.cells.resize(static_cast<std::size_t>(s.x.n) * s.y.n);
  if (s.shards < 1 || s.shard < 0 || s.shard >= s.shards)
    throw SpecError("sweep shard " + std::to_string(s.shard) + " of " + std::to_string(s.shards));
  for (int j = 0; j < s.y.n; ++j) {
    for (int i = 0; i < s.x.n; ++i) {
      SweepCell& c = r.cells[static_cast<std::size_t>(j) * s.x.n + i];
      c.x = s.x.value(i);
      c.y = s.y.value(j);
    }
  }
  std::vector<int> rows;
  for (int j = s.shard; j < s.y.n; j += s.shards) rows.push_back(j);
  parallelFor(static_cast<int>(rows.size()), s.threads, [&](int row) {
    const int j = rows[static_cast<std::size_t>(row)];
    for (int i = 0; i < s.x.n; ++i) {
      SweepCell& c = r.cells[static_cast<std::size_t>(j) * s.x.n + i];
      Gains g = s.fixed;
      gainRef(g, s.x.gain) = s.x.gain.scale * c.x;
      gainRef(g, s.y.gain) = s.y.gain.scale * c.y;
      const SampledRun out = run(pr, *s.plant, feedbackRow(pr.ss, *s.plant, g), s.run);
      c.cls = out.cls;
      c.fall_time = out.fall_time;
      c.linear_fall_time = out.linear_fall_time;
      c.final_amplitude = out.final_amplitude;
      c.radius = multipliers(sampledMap(reduced, feedbackRow(reduced, *s.plant, g), s.run.period,
                                        s.run.delay_steps)
                                 .G)
                     .radius;
    }
  });
  return r;
}

}  // namespace balance::sim
