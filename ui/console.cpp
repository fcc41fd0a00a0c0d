#include "ui/console.h"

namespace balance::ui {

Console::Console(SdlWindow& window) : window_(window), layer_(window, "the console") {}

void Console::handleEvent(const SDL_Event& e) {
  if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_F1 && e.key.repeat == 0) {
    visible_ = !visible_;
  }
  layer_.handleEvent(e);
}

ConsoleActions Console::draw(const ConsoleModel& m) {
  ConsoleActions actions;
  layer_.beginFrame();
  if (visible_) {
    if (m.session != nullptr) {
      drawSessionPanel(*m.session, actions, layer_.rects(), note_);
    } else {
      drawTrialControlPanel(m.trial, actions, layer_.rects());
    }
    // A session's panel is taller than the trial's: the left column moves down under it.
    const float shift = m.session != nullptr ? kSessionPanelHeight + 20 - 170 : 0;
    drawDevicePanel(m.device, 170 + shift);
    drawFrameTimingPanel(m.timing, 330 + shift);
    if (m.series != nullptr) drawLivePlotPanel(*m.series);
    if (m.chart != nullptr) drawStabilityChartPanel(*m.chart);
  }
  layer_.endFrame();
  return actions;
}

std::optional<ControlRect> Console::controlRect(std::string_view id) const {
  return layer_.controlRect(id);
}

}  // namespace balance::ui
