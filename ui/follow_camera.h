#pragma once
// The aim of a following view (ui/scenes/stick_cart_scene.cpp): a critically damped
// second-order follower of the displayed position x_d of the plant's first coordinate (the
// stick's base),
//   a'' = w^2 (x_d - a) - 2 w a',                                                    (1)
// at rest at the initial position for t <= 0 (the history before t = 0 is the initial state).
// Critically damped: the aim never overshoots the base (a swing past it and back would read
// as base motion); it lags a base moving at constant speed v by 2 v / w, and moves with
// w^2 / (w^2 + W^2) of a base oscillating at W rad/s.
//
// A pure function of the displayed history, so a frame drawn live and the same frame drawn
// later by `render --db` (the trial re-simulated bit for bit) get the same aim: the aim at
// display time t depends only on x_d(s) for s <= t, i.e. on the plant's stored samples up
// to t - visual delay, with the display's interpolation between them (linear: the input of
// (1) is linear between samples; hold: constant), and (1) is solved exactly over each
// physics step (followStep). It does not depend on when, how often or how far ahead of t
// the camera is asked: the samples are read from the simulation's history at their step
// index, never at a frame time. sim/ has no camera: this is the subject's view.

#include <cstdint>
#include <vector>

#include "sim/delay_line.h"
#include "sim/simulation.h"
#include "ui/view.h"

namespace balance::ui {

// (a, a') of eq. (1).
struct FollowerState {
  double a = 0;  // m
  double v = 0;  // m/s
};

// The exact solution of (1) after h >= 0 seconds from `s`, for the input x_d = x0 + slope t
// (the particular solution x0 + slope t - 2 slope / w plus the critically damped
// homogeneous one (A + B t) e^(-w t)); w = 0: the aim coasts (a'' = 0).
FollowerState followStep(const FollowerState& s, double w, double h, double x0, double slope);

class FollowCamera {
 public:
  // The most sim time the simulation may step between two calls of aimAt: the simulation
  // keeps 0.5 s of history beyond its delays (sim/simulation.cpp), and the camera reads
  // each step from there once. The real-time loops step at most 50 ms per frame
  // (kMaxCatchUpSeconds of app/realtime/step_scheduler.h); the frame renderer one step.
  static constexpr double kMaxReadGapSeconds = 0.25;

  // A camera for the trial of `s`, with natural frequency `rate` (rad/s, >= 0;
  // Scene::cameraRate). rate = 0 (a fixed view): the aim stays at the initial position and
  // nothing is read. `s` may have stepped already (at most kMaxReadGapSeconds).
  FollowCamera(const sim::Simulation& s, double rate);

  // The aim at display time t (s), the time the frame passes to s.shownAt(t): the frame
  // shows the plant at t - visual delay, so t <= s.time() + visual delay. Reads the steps of
  // `s` not read yet. Throws std::logic_error when `s` is not this camera's trial (another
  // dt or delay, or fewer steps than already read), when more than kMaxReadGapSeconds of
  // steps went unread, for a t later than the history or older than the camera keeps.
  CameraAim aimAt(const sim::Simulation& s, double t);
  // Reads the steps of `s` not read yet, with the checks of aimAt: for a caller that asks
  // for an aim less often than every kMaxReadGapSeconds (`render --fps 0.5` calls this after
  // every step and aimAt per frame).
  void follow(const sim::Simulation& s);

  double rate() const { return rate_; }

 private:
  struct Sample {
    double x = 0;       // m, the plant's first coordinate at step j
    FollowerState aim;  // the follower at t_j (display time t_j + visual delay)
  };
  void readUpTo(const sim::Simulation& s, std::int64_t newest);
  const Sample& sample(std::int64_t j) const;
  double slope(const Sample& from, const Sample& to) const;

  double rate_;
  double dt_;
  double delay_;
  sim::Interpolation interp_;
  double x0_;  // m, the initial position (the history before t = 0)
  std::vector<Sample> ring_;
  std::int64_t newest_ = -1;  // step index of the newest sample read
};

}  // namespace balance::ui
