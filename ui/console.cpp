#include "ui/console.h"

#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <stdexcept>

#include "ui/third_party/imgui_opengl3_backend.h"

namespace balance::ui {

Console::Console(SdlWindow& window) : window_(window) {
  IMGUI_CHECKVERSION();
  ctx_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini: the layout is the program's, the same every run
  ImGui::StyleColorsDark();
  if (!balanceImGuiOpenGl3LoadFunctions(window.procAddress())) {
    ImGui::DestroyContext(ctx_);
    throw std::runtime_error("the console cannot load its GL functions");
  }
  if (!ImGui_ImplSDL2_InitForOpenGL(window.handle(), window.context()) ||
      !ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(ctx_);
    throw std::runtime_error("the console's ImGui backends did not start");
  }
}

Console::~Console() {
  ImGui::SetCurrentContext(ctx_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext(ctx_);
}

void Console::handleEvent(const SDL_Event& e) {
  ImGui::SetCurrentContext(ctx_);
  if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_F1 && e.key.repeat == 0) {
    visible_ = !visible_;
  }
  ImGui_ImplSDL2_ProcessEvent(&e);
}

ConsoleActions Console::draw(const ConsoleModel& m) {
  ImGui::SetCurrentContext(ctx_);
  ConsoleActions actions;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  rects_.clear();
  if (visible_) {
    if (m.session != nullptr) {
      drawSessionPanel(*m.session, actions, rects_, note_);
    } else {
      drawTrialControlPanel(m.trial, actions, rects_);
    }
    // A session's panel is taller than the trial's: the left column moves down under it.
    const float shift = m.session != nullptr ? kSessionPanelHeight + 20 - 170 : 0;
    drawDevicePanel(m.device, 170 + shift);
    drawFrameTimingPanel(m.timing, 330 + shift);
    if (m.series != nullptr) drawLivePlotPanel(*m.series);
  }
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return actions;
}

std::optional<ControlRect> Console::controlRect(std::string_view id) const {
  const auto it = rects_.find(id);
  if (it == rects_.end()) return std::nullopt;
  return it->second;
}

}  // namespace balance::ui
