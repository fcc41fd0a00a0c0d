// A protocol session: what the experimenter runs (balancelab run --window).

#include <imgui.h>

#include <cstring>

#include "ui/panels/panel_window.h"
#include "ui/panels/panels.h"

namespace balance::ui {

namespace {

constexpr float kListHeight = 120.0f;  // px: about six trial rows, then it scrolls

void recordRect(ControlRects& rects, const char* id) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects[id] = ControlRect{a.x, a.y, b.x, b.y};
}

bool button(const char* label, const char* id, bool enabled, float width, ControlRects& rects) {
  ImGui::BeginDisabled(!enabled);
  const bool pressed = ImGui::Button(label, ImVec2(width, 0));
  ImGui::EndDisabled();
  recordRect(rects, id);
  return pressed && enabled;
}

}  // namespace

void drawSessionPanel(const SessionView& s, ConsoleActions& actions, ControlRects& rects,
                      std::span<char> note) {
  // The left column's first panel (the console puts Device and Frame timing below it).
  beginPanel("Session", ImVec2(kPanelMargin, kPanelMargin),
             ImVec2(kSessionPanelWidth, kSessionPanelHeight));
  ImGui::Text("%s", s.study.c_str());
  ImGui::TextDisabled("%s", s.protocol.c_str());
  ImGui::Text("subject %s   seed %llu", s.subject.c_str(), static_cast<unsigned long long>(s.seed));
  ImGui::Text("%s", s.phase.c_str());
  ImGui::TextWrapped("%s", s.status.c_str());

  if (button(s.start_label.empty() ? "Start" : s.start_label.c_str(), "start", s.can_start, 80,
             rects)) {
    actions.start = true;
  }
  ImGui::SameLine();
  if (button(s.pause_pending ? "Pausing" : "Pause", "pause", s.can_pause, 70, rects)) {
    actions.pause = true;
  }
  ImGui::SameLine();
  if (button("Abort trial", "abort_trial", s.can_abort_trial, 90, rects))
    actions.abort_trial = true;
  ImGui::SameLine();
  if (button("Abort session", "abort_session", s.can_abort_session, 100, rects)) {
    actions.abort_session = true;
  }

  ImGui::Separator();
  ImGui::BeginChild("trials", ImVec2(0, kListHeight), true);
  if (ImGui::BeginTable("trial_list", 4,
                        ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("#");
    ImGui::TableSetupColumn("condition");
    ImGui::TableSetupColumn("outcome");
    ImGui::TableSetupColumn("s");
    ImGui::TableHeadersRow();
    for (const SessionTrialRow& r : s.trials) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d", r.index);
      ImGui::TableNextColumn();
      ImGui::Text("%s%s%s", r.practice ? "(practice) " : "", r.condition.c_str(),
                  r.attempt > 0 ? " (repeat)" : "");
      ImGui::TableNextColumn();
      const bool good = r.outcome == "succeeded";
      ImGui::TextColored(good ? ImVec4(0.5f, 0.9f, 0.5f, 1) : ImVec4(1, 0.7f, 0.4f, 1), "%s",
                         r.outcome.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", r.survival_s);
    }
    if (!s.trials.empty() && ImGui::GetScrollY() >= ImGui::GetScrollMaxY())
      ImGui::SetScrollHereY(1.0f);
    ImGui::EndTable();
  }
  ImGui::EndChild();

  ImGui::SetNextItemWidth(kSessionPanelWidth - 110);
  ImGui::InputText("##note", note.data(), note.size());
  recordRect(rects, "note_field");
  ImGui::SameLine();
  if (button("Log note", "log_note", !s.finished && note[0] != '\0', 80, rects)) {
    actions.note = note.data();
    std::memset(note.data(), 0, note.size());
  }
  if (!s.notes.empty()) ImGui::TextDisabled("last note: %s", s.notes.back().c_str());
  ImGui::TextDisabled("F1 hides this console");
  ImGui::End();
}

}  // namespace balance::ui
