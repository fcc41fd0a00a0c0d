#include "ui/setup_screen.h"

#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <GL/glcorearb.h>

#include <stdexcept>

#include "ui/third_party/imgui_opengl3_backend.h"

namespace balance::ui {

SetupScreen::SetupScreen(SdlWindow& window) : window_(window) {
  IMGUI_CHECKVERSION();
  ctx_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is the program's, the same every run
  ImGui::StyleColorsDark();
  const GetProcAddressFn get = window.procAddress();
  clear_color_ = reinterpret_cast<PFNGLCLEARCOLORPROC>(get("glClearColor"));
  clear_ = reinterpret_cast<PFNGLCLEARPROC>(get("glClear"));
  viewport_ = reinterpret_cast<PFNGLVIEWPORTPROC>(get("glViewport"));
  if (clear_color_ == nullptr || clear_ == nullptr || viewport_ == nullptr ||
      !balanceImGuiOpenGl3LoadFunctions(get)) {
    ImGui::DestroyContext(ctx_);
    throw std::runtime_error("the set-up screen cannot load its GL functions");
  }
  if (!ImGui_ImplSDL2_InitForOpenGL(window.handle(), window.context()) ||
      !ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext(ctx_);
    throw std::runtime_error("the set-up screen's ImGui backends did not start");
  }
}

SetupScreen::~SetupScreen() {
  ImGui::SetCurrentContext(ctx_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext(ctx_);
}

void SetupScreen::handleEvent(const SDL_Event& e) {
  ImGui::SetCurrentContext(ctx_);
  ImGui_ImplSDL2_ProcessEvent(&e);
}

SetupActions SetupScreen::draw(const SetupView& v, SetupFields& f) {
  ImGui::SetCurrentContext(ctx_);
  viewport_(0, 0, window_.width(), window_.height());
  clear_color_(0.08f, 0.08f, 0.1f, 1.0f);
  clear_(GL_COLOR_BUFFER_BIT);
  SetupActions actions;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  rects_.clear();
  drawSetupPanel(v, f, actions, rects_);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return actions;
}

std::optional<ControlRect> SetupScreen::controlRect(std::string_view id) const {
  const auto it = rects_.find(id);
  if (it == rects_.end()) return std::nullopt;
  return it->second;
}

}  // namespace balance::ui
