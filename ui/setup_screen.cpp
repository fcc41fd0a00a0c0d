#include "ui/setup_screen.h"

#include <GL/glcorearb.h>

#include <stdexcept>

namespace balance::ui {

SetupScreen::SetupScreen(SdlWindow& window) : window_(window), layer_(window, "the set-up screen") {
  const GetProcAddressFn get = window.procAddress();
  clear_color_ = reinterpret_cast<PFNGLCLEARCOLORPROC>(get("glClearColor"));
  clear_ = reinterpret_cast<PFNGLCLEARPROC>(get("glClear"));
  viewport_ = reinterpret_cast<PFNGLVIEWPORTPROC>(get("glViewport"));
  if (clear_color_ == nullptr || clear_ == nullptr || viewport_ == nullptr) {
    throw std::runtime_error("the set-up screen cannot load its GL functions");
  }
}

void SetupScreen::handleEvent(const SDL_Event& e) {
  layer_.handleEvent(e);
}

SetupActions SetupScreen::draw(const SetupView& v, SetupFields& f) {
  viewport_(0, 0, window_.width(), window_.height());
  clear_color_(0.08f, 0.08f, 0.1f, 1.0f);
  clear_(GL_COLOR_BUFFER_BIT);
  SetupActions actions;
  layer_.beginFrame();
  drawSetupPanel(v, f, actions, layer_.rects());
  layer_.endFrame();
  return actions;
}

std::optional<ControlRect> SetupScreen::controlRect(std::string_view id) const {
  return layer_.controlRect(id);
}

}  // namespace balance::ui
