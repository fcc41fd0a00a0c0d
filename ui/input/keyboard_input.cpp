#include "ui/input/keyboard_input.h"

namespace balance::ui {

void KeyboardInput::handle(const SDL_Event& e, std::int64_t t_ns, InputTimeline& out,
                           std::vector<DeviceEvent>& /*events*/) {
  if ((e.type != SDL_KEYDOWN && e.type != SDL_KEYUP) || e.key.repeat != 0) return;
  const bool down = e.type == SDL_KEYDOWN;
  const SDL_Keycode k = e.key.keysym.sym;
  if (k == SDLK_LEFT || k == SDLK_a) {
    left_ = down;
  } else if (k == SDLK_RIGHT || k == SDLK_d) {
    right_ = down;
  } else {
    return;
  }
  value_ = (right_ ? level_ : 0.0) - (left_ ? level_ : 0.0);
  out.push(t_ns, value_);
}

}  // namespace balance::ui
