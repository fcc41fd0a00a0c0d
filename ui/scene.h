#pragma once
// Sim state -> draw list: the subject's view of one plant.
//
// The scene draws only the state it is given (the DISPLAYED state, already delayed by the
// visual delay: sim::Simulation::shownAt), so nothing on screen gives away the true,
// undelayed state. The metres-to-pixels scale is fixed once, when the scene is made, from
// the plant's parameters and limits (not from the state), so the picture never zooms.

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
  // The region the scene can occupy while the plant is within its failure limits.
  virtual WorldBox bounds() const = 0;
  virtual void draw(const sim::State& shown, const std::optional<TargetZone>& target,
                    DrawList& out) const = 0;
};

// The scene of this plant (ui/scenes/*.cpp). The plant must outlive nothing: the scene
// copies the parameters it needs.
std::unique_ptr<PlantScene> makePlantScene(const sim::Plant& plant);

class Scene {
 public:
  Scene(const sim::Plant& plant, int width_px, int height_px);

  const View& view() const { return view_; }
  const PlantScene& plantScene() const { return *plant_; }
  // Clears `out` and fills it with the plant at `shown` and the overlay.
  void build(const sim::State& shown, const SceneOverlay& overlay, DrawList& out) const;

 private:
  std::unique_ptr<PlantScene> plant_;
  View view_;
};

}  // namespace balance::ui
