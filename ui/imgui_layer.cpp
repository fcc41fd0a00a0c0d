#include "ui/imgui_layer.h"

#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include <stdexcept>

#include "ui/third_party/imgui_opengl3_backend.h"

namespace balance::ui {

ImGuiLayer::ImGuiLayer(SdlWindow& window, const std::string& what) {
  IMGUI_CHECKVERSION();
  ctx_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(ctx_);
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  if (!balanceImGuiOpenGl3LoadFunctions(window.procAddress())) {
    ImGui::DestroyContext(ctx_);
    throw std::runtime_error(what + " cannot load its GL functions");
  }
  if (!ImGui_ImplSDL2_InitForOpenGL(window.handle(), window.context())) {
    ImGui::DestroyContext(ctx_);
    throw std::runtime_error(what + ": ImGui's SDL backend did not start");
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext(ctx_);
    throw std::runtime_error(what + ": ImGui's OpenGL backend did not start");
  }
}

ImGuiLayer::~ImGuiLayer() {
  ImGui::SetCurrentContext(ctx_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext(ctx_);
}

void ImGuiLayer::handleEvent(const SDL_Event& e) {
  ImGui::SetCurrentContext(ctx_);
  ImGui_ImplSDL2_ProcessEvent(&e);
}

void ImGuiLayer::beginFrame() {
  rects_.clear();
  ImGui::SetCurrentContext(ctx_);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::endFrame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

std::optional<ControlRect> ImGuiLayer::controlRect(std::string_view id) const {
  const auto it = rects_.find(id);
  if (it == rects_.end()) return std::nullopt;
  return it->second;
}

}  // namespace balance::ui
