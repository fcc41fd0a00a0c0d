// The trial's controls: what the experimenter presses.

#include <imgui.h>

#include "ui/panels/panel_window.h"
#include "ui/panels/panels.h"

namespace balance::ui {

namespace {

void recordRect(ControlRects& rects, const char* id) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects[id] = ControlRect{a.x, a.y, b.x, b.y};
}

}  // namespace

void drawTrialControlPanel(const TrialView& t, ConsoleActions& actions, ControlRects& rects) {
  beginPanel("Trial", ImVec2(kPanelMargin, kPanelMargin), ImVec2(340, 0));
  ImGui::Text("%s, %s control", t.plant.c_str(), t.actuation.c_str());
  ImGui::Text("input: %s   visual delay: %.3f s", t.input_source.c_str(), t.visual_delay_s);
  ImGui::Text("sim time: %.3f s", t.sim_time_s);
  ImGui::Text("status: %s", t.status.c_str());
  if (t.paused) {
    ImGui::BeginDisabled(!t.can_resume);
    if (ImGui::Button("Resume", ImVec2(90, 0))) actions.resume = true;
    ImGui::EndDisabled();
    recordRect(rects, "resume");
  } else {
    if (ImGui::Button("Pause", ImVec2(90, 0))) actions.pause = true;
    recordRect(rects, "pause");
  }
  ImGui::SameLine();
  if (ImGui::Button("Restart", ImVec2(90, 0))) actions.restart = true;
  recordRect(rects, "restart");
  ImGui::SameLine();
  if (ImGui::Button("Quit", ImVec2(70, 0))) actions.quit = true;
  recordRect(rects, "quit");
  ImGui::TextDisabled("F1 hides this console");
  ImGui::End();
}

}  // namespace balance::ui
