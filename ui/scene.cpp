#include "ui/scene.h"

#include <algorithm>

#include "ui/color.h"

namespace balance::ui {

namespace {

// Overlay text sizes as fractions of the surface height: legible from a subject's seat
// without covering the plant.
constexpr double kMessageSize = 1.0 / 16.0;
constexpr double kMessageBaseline = 0.10;  // from the top
constexpr double kCountdownSize = 1.0 / 4.0;

}  // namespace

Scene::Scene(const sim::Plant& plant, int width_px, int height_px)
    : plant_(makePlantScene(plant)), view_(fitView(plant_->bounds(), width_px, height_px)) {}

void Scene::build(const sim::State& shown, const SceneOverlay& overlay, DrawList& out) const {
  out.clear(palette::kBackground);
  plant_->draw(shown, overlay.target, out);
  const double h = view_.height_px;
  if (!overlay.message.empty()) {
    out.add("message", Text{overlay.message, {0.5 * view_.width_px, kMessageBaseline * h + kMessageSize * h},
                            kMessageSize * h, palette::kText, Align::Centre});
  }
  if (!overlay.countdown.empty()) {
    out.add("countdown", Text{overlay.countdown, {0.5 * view_.width_px, 0.5 * h + 0.35 * kCountdownSize * h},
                              kCountdownSize * h, palette::kText, Align::Centre});
  }
}

}  // namespace balance::ui
