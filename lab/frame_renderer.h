#pragma once
// PNG frames of a trial as the subject saw it, off-screen (OSMesa), scheduled on sim time:
// frame i is presented at t_i = from + i / fps and shows Simulation::shownAt(t_i), the
// plant's state at t_i - visual delay, i.e. exactly what the subject's screen showed at t_i.
//
// The caller steps the simulation (model subject, logged input, a session) and calls
// renderDue() after each step; every frame whose time the history now covers is drawn.
// Drawing only needs the history up to t_i, so the frames do not depend on who steps or
// how far ahead: a logged trial re-simulated from its database and the same trial run from
// options give the same pictures (tests/ui/render_db_test.cpp).
//
// Output: DIR/frame_NNNNNN.png and DIR/frames.csv (frame, t_s, shown_state_t_s, file).

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "data/table_writer.h"
#include "sim/simulation.h"
#include "ui/follow_camera.h"
#include "ui/gl/gl_renderer.h"
#include "ui/osmesa_surface.h"
#include "ui/png_queue.h"
#include "ui/scene.h"

namespace balance::lab {

struct FrameRendererOptions {
  int width = 1280, height = 720;  // px
  double fps = 60;                 // frames per second of sim time
  double from = 0;                 // s, the first frame's sim time
  double to = 1e300;               // s, no frame after this sim time
  ui::SceneOverlay overlay;
};

// The frames' directory cannot be created or written (the command names its option).
class FrameDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FrameRenderer {
 public:
  // Creates `dir`. Throws FrameDirError (directory), std::runtime_error (no off-screen GL).
  FrameRenderer(const sim::Plant& plant, std::string dir, FrameRendererOptions options);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Draws every frame not drawn yet with t_i <= s.time() (and, once the plant has failed,
  // t_i <= its failure time: the trial ends at the fall).
  void renderDue(const sim::Simulation& s);
  // Waits for the PNG writer and closes frames.csv. Throws std::runtime_error.
  void finish();

  std::int64_t frames() const { return frames_; }
  double renderSeconds() const { return render_s_; }  // render + read-back
  double pngWaitSeconds() const { return wait_s_; }   // waiting for the PNG writer
  int msaaSamples() const { return renderer_->samples(); }
  double lastFrameTime() const;  // s, -1 before the first frame

 private:
  double frameTime(std::int64_t i) const;

  std::string dir_;
  FrameRendererOptions opt_;
  std::unique_ptr<ui::OsMesaSurface> surface_;
  std::unique_ptr<ui::GlRenderer> renderer_;
  std::unique_ptr<ui::Scene> scene_;
  std::optional<ui::FollowCamera> camera_;  // made at the first renderDue: one per trial
  ui::PngQueue pngs_;
  ui::DrawList list_;
  std::unique_ptr<data::TableWriter> index_;  // frames.csv
  std::int64_t frames_ = 0;
  double render_s_ = 0, wait_s_ = 0;
};

}  // namespace balance::lab
