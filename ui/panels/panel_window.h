#pragma once
// How every console panel opens its window: at a first position and size (px from the
// window's top left), which the experimenter may then move and resize (ImGui keeps them from
// then on); a height of 0 fits the window to its contents. End it with ImGui::End().

#include <imgui.h>

namespace balance::ui {

inline constexpr float kPanelMargin = 10.0f;  // px, between a panel and the window's edge

inline void beginPanel(const char* title, ImVec2 first_pos, ImVec2 first_size) {
  ImGui::SetNextWindowPos(first_pos, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(first_size, ImGuiCond_FirstUseEver);
  ImGui::Begin(title);
}

// The x of a panel `width` px wide in the right column, kPanelMargin from the right edge.
inline float rightColumnX(float width) {
  return ImGui::GetIO().DisplaySize.x - width - kPanelMargin;
}

}  // namespace balance::ui
