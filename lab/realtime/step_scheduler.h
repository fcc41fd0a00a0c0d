#pragma once
// Physics at a fixed step against the wall clock, with bounded catch-up (as MuJoCo's
// `simulate`: step while the simulation lags wall time, within a budget; past a named
// misalignment, re-synchronise instead of racing to catch up).
//
// Step k covers sim time [k dt, (k+1) dt). It is due once wall time has reached the end of
// that interval, origin + (k+1) dt, and its input is the one at its start, origin + k dt
// (the latest event not later than the step). So after a frame's steps the simulation's
// newest state (at steps x dt) is the last one not later than now: no state is ever
// computed ahead of the wall clock.
// Pausing stops the sim clock: wall time spent paused is added to the origin.

#include <cstdint>
#include <vector>

namespace balance::lab {

// At most this much sim time is run in one frame (s). A frame that finds more due runs
// this much and leaves the rest for the next frames.
inline constexpr double kMaxCatchUpSeconds = 0.050;
// When the simulation lags wall time by more than this (s) after a frame's steps (a stall:
// the process was descheduled, a disk hiccup), the lag is forgiven: the origin moves
// forward, the lost wall time is counted, and the simulation carries on from where it was.
inline constexpr double kResyncLagSeconds = 0.200;

class StepScheduler {
 public:
  explicit StepScheduler(double dt);

  // Sim time 0 is now_ns: step 0 is due at now_ns + dt.
  void start(std::int64_t now_ns);
  // How many steps to run now, given that `steps_done` steps have run. 0 while paused.
  int due(std::int64_t now_ns, std::int64_t steps_done);

  void pause(std::int64_t now_ns);
  // steps_done: the steps run so far (the next step is the first on the shifted clock).
  void resume(std::int64_t now_ns, std::int64_t steps_done);
  bool paused() const { return paused_; }

  // Wall time (ns) at which step k's input is sampled: origin + k dt, with the origin in
  // force when step k ran (re-syncs and pauses move it for the steps after them).
  std::int64_t wallTimeOfStep(std::int64_t k) const;
  // Sim time (s) that corresponds to wall time now_ns (the clock the frames are shown on).
  double simTimeAt(std::int64_t now_ns) const;

  int resyncs() const { return resyncs_; }
  double lostSeconds() const { return lost_ns_ * 1e-9; }
  double dt() const { return dt_; }

 private:
  double dt_;
  std::int64_t dt_ns_;  // dt in ns, rounded (1 kHz: exactly 1'000'000)
  std::int64_t origin_ns_ = 0;
  struct Segment {
    std::int64_t first_step;  // steps >= first_step use origin_ns
    std::int64_t origin_ns;
  };
  std::vector<Segment> history_;  // earlier origins, oldest first (shifts are rare)
  std::int64_t paused_at_ = 0;
  bool paused_ = false;
  int resyncs_ = 0;
  std::int64_t lost_ns_ = 0;
};

}  // namespace balance::lab
