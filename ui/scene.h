#pragma once
// Sim state -> draw list: the subject's view of one plant.
//
// The scene draws only what it is given: the DISPLAYED state (already delayed by the visual
// delay: sim::Simulation::shownAt), so nothing on screen gives away the true, undelayed
// state, and the camera's aim (ui/follow_camera.h, itself a function of the displayed
// history), so the same frame time draws the same picture live and in `render --db`. The
// metres-to-pixels scale is fixed once, when the scene is made, from the plant's parameters
// and limits (not from the state), so the picture never zooms. Most views are fixed; the
// stick's follows its base (a base with no track can go anywhere).

#include <memory>
#include <optional>
#include <string>

#include "sim/plant.h"
#include "ui/draw_list.h"
#include "ui/view.h"

namespace balance::ui {

// A target zone in the unit of the plant's first coordinate: metres along the beam for the
// ball and the cart (x), metres along the track for the stick's base (x), radians of the
// pendulum's angle for the reaction wheel (phi).
struct TargetZone {
  double lo = 0;
  double hi = 0;
};

// What is drawn over the plant: the protocol's target zone, a short message ("rest",
// "trial 4 of 20"; '\n' starts a new line) near the top and a large countdown in the middle
// (empty = none). hide_plant: the text alone (rest, instructions, between trials).
struct SceneOverlay {
  std::optional<TargetZone> target;
  std::string message;
  std::string countdown;
  bool hide_plant = false;
};

// The overlay's message and countdown (text items, in pixels) for a surface of this size.
void addOverlayText(const SceneOverlay& overlay, double width_px, double height_px, DrawList& out);

// One plant's drawing, in world coordinates.
class PlantScene {
 public:
  virtual ~PlantScene() = default;
  // The region the view must show, placed as when the view is centred on the box's centre:
  // the scene occupies no more while the plant is within its failure limits (a following
  // view shifts the box horizontally, with viewCentre).
  virtual WorldBox bounds() const = 0;
  // The view's centre for this frame. Fixed views: the centre of bounds(), whatever the
  // state and the aim.
  virtual Vec2 viewCentre(const sim::State& shown, const CameraAim& aim) const;
  // The natural frequency (rad/s) of the camera that feeds viewCentre its aim
  // (ui/follow_camera.h); 0 for a fixed view.
  virtual double cameraRate() const { return 0.0; }
  // `view` is this frame's view (viewCentre's centre): what is visible of the world.
  virtual void draw(const sim::State& shown, const std::optional<TargetZone>& target,
                    const View& view, DrawList& out) const = 0;
};

// The scene of this plant (ui/scenes/*.cpp). The plant must outlive nothing: the scene
// copies the parameters it needs.
std::unique_ptr<PlantScene> makePlantScene(const sim::Plant& plant);

class Scene {
 public:
  Scene(const sim::Plant& plant, int width_px, int height_px);

  // The scale and size of every frame's view, centred as a fixed view is (a following view
  // moves its centre: build() returns each frame's view).
  const View& view() const { return view_; }
  const PlantScene& plantScene() const { return *plant_; }
  // The view of one frame: view() centred where the plant scene puts it for this state and aim.
  View viewAt(const sim::State& shown, const CameraAim& aim) const;
  // Clears `out`, fills it with the plant at `shown` seen from `aim` and the overlay, and
  // returns the view to render it with (viewAt(shown, aim)).
  [[nodiscard]] View build(const sim::State& shown, const CameraAim& aim,
                           const SceneOverlay& overlay, DrawList& out) const;
  // The natural frequency (rad/s) of this scene's camera, for ui::FollowCamera; 0: fixed view.
  double cameraRate() const { return plant_->cameraRate(); }

 private:
  std::unique_ptr<PlantScene> plant_;
  View view_;
};

}  // namespace balance::ui
