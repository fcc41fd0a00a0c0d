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
constexpr double kLineSpacing = 1.4;  // baseline to baseline, in text heights

}  // namespace

void addOverlayText(const SceneOverlay& overlay, double width_px, double height_px, DrawList& out) {
  const double h = height_px;
  // One text item per line: the first keeps the name "message" (tests find it by name).
  std::size_t begin = 0;
  for (int line = 0; begin < overlay.message.size(); ++line) {
    std::size_t end = overlay.message.find('\n', begin);
    if (end == std::string::npos) end = overlay.message.size();
    const double y = kMessageBaseline * h + (1 + kLineSpacing * line) * kMessageSize * h;
    out.add(line == 0 ? "message" : "message_line", Text{overlay.message.substr(begin, end - begin),
                                                         {0.5 * width_px, y},
                                                         kMessageSize * h,
                                                         palette::kText,
                                                         Align::Centre});
    begin = end + 1;
  }
  if (!overlay.countdown.empty()) {
    out.add("countdown", Text{overlay.countdown,
                              {0.5 * width_px, 0.5 * h + 0.35 * kCountdownSize * h},
                              kCountdownSize * h,
                              palette::kText,
                              Align::Centre});
  }
}

Scene::Scene(const sim::Plant& plant, int width_px, int height_px)
    : plant_(makePlantScene(plant)), view_(fitView(plant_->bounds(), width_px, height_px)) {}

Vec2 PlantScene::viewCentre(const sim::State& /*shown*/, const CameraAim& /*aim*/) const {
  const WorldBox b = bounds();
  return {0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max)};
}

View Scene::viewAt(const sim::State& shown, const CameraAim& aim) const {
  View v = view_;
  v.centre = plant_->viewCentre(shown, aim);
  return v;
}

View Scene::build(const sim::State& shown, const CameraAim& aim, const SceneOverlay& overlay,
                  DrawList& out) const {
  const View v = viewAt(shown, aim);
  out.clear(palette::kBackground);
  if (!overlay.hide_plant) plant_->draw(shown, overlay.target, v, out);
  addOverlayText(overlay, v.width_px, v.height_px, out);
  return v;
}

}  // namespace balance::ui
