// The set-up screen: protocol, subject, seed, database, device, Start (balancelab with no
// subcommand). Every rejected value has its reason on the line under its field.

#include <imgui.h>

#include "ui/panels/panels.h"

namespace balance::ui {

namespace {

const ImVec4 kError(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kGood(0.5f, 0.9f, 0.5f, 1.0f);
constexpr float kLabelWidth = 130.0f;  // px: the labels' column

void recordRect(ControlRects& rects, const std::string& id) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects[id] = ControlRect{a.x, a.y, b.x, b.y};
}

void reason(const std::string& text) {
  if (text.empty()) return;
  ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kLabelWidth);
  ImGui::PushStyleColor(ImGuiCol_Text, kError);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

// A labelled text field; true when edited this frame.
bool field(const char* label, const std::string& id, TextField& f, float width, ControlRects& rects,
           const char* hint = "") {
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(label);
  ImGui::SameLine(kLabelWidth + ImGui::GetStyle().WindowPadding.x);
  ImGui::SetNextItemWidth(width);
  const std::string imgui_id = "##" + id;
  const bool changed = ImGui::InputTextWithHint(imgui_id.c_str(), hint, f.buf.data(), f.buf.size());
  recordRect(rects, id);
  return changed;
}

// A window's row: its label, a checkbox (`check_id`) and the number of the display it goes
// to (the field `display_id`_field), a hint, and the field's reason under them.
struct WindowRow {
  const char* label;
  const char* check_text;
  const char* check_id;
  const char* display_id;
  const char* hint;
};
bool windowRow(const WindowRow& row, bool& checked, TextField& display, const std::string& error,
               ControlRects& rects) {
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(row.label);
  ImGui::SameLine(kLabelWidth + ImGui::GetStyle().WindowPadding.x);
  bool edited = ImGui::Checkbox(row.check_text, &checked);
  recordRect(rects, row.check_id);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(50);
  const std::string imgui_id = std::string("##") + row.display_id;
  if (ImGui::InputText(imgui_id.c_str(), display.buf.data(), display.buf.size())) edited = true;
  recordRect(rects, std::string(row.display_id) + "_field");
  ImGui::SameLine();
  ImGui::TextDisabled("%s", row.hint);
  reason(error);
  return edited;
}

}  // namespace

void drawSetupPanel(const SetupView& v, SetupFields& f, SetupActions& actions,
                    ControlRects& rects) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->WorkPos);
  ImGui::SetNextWindowSize(vp->WorkSize);
  ImGui::Begin("Set up a session", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  const float wide = ImGui::GetContentRegionAvail().x - kLabelWidth - 90;

  // Protocol: a path, or one of the bundled protocols.
  if (field("Protocol", "protocol_field", f.protocol, wide, rects,
            "path of a protocol file (.toml)")) {
    actions.edited = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Load", ImVec2(70, 0))) actions.load = true;
  recordRect(rects, "load");
  reason(v.protocol_error);
  if (!v.library.empty()) {
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kLabelWidth);
    ImGui::TextDisabled("bundled (%s):", v.library_dir.c_str());
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kLabelWidth);
    ImGui::BeginChild("library", ImVec2(wide, 22.0f * std::min<float>(5, v.library.size()) + 8),
                      true);
    for (std::size_t i = 0; i < v.library.size(); ++i) {
      const std::string label = v.library[i] + "##lib" + std::to_string(i);
      if (ImGui::Selectable(label.c_str(), f.protocol.str() == v.library[i])) {
        actions.pick = static_cast<int>(i);
      }
      recordRect(rects, "library_" + std::to_string(i));
    }
    ImGui::EndChild();
  }
  if (!v.diagnostics.empty()) {
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kLabelWidth);
    ImGui::BeginChild("diagnostics", ImVec2(0, 110), true, ImGuiWindowFlags_HorizontalScrollbar);
    ImGui::PushStyleColor(ImGuiCol_Text, kError);
    for (const std::string& d : v.diagnostics) ImGui::TextUnformatted(d.c_str());
    ImGui::PopStyleColor();
    ImGui::EndChild();
  }
  if (v.loaded) {
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kLabelWidth);
    ImGui::TextColored(kGood, "%s: %s", v.study.c_str(), v.summary.c_str());
    for (const std::string& b : v.blocks) {
      ImGui::SetCursorPosX(ImGui::GetCursorPosX() + kLabelWidth);
      ImGui::TextDisabled("%s", b.c_str());
    }
  }
  ImGui::Separator();

  // Who, and where the trials go.
  if (field("Subject code", "subject_field", f.subject, 200, rects, "e.g. S01 (never a name)")) {
    actions.edited = true;
  }
  reason(v.subject_error);
  for (std::size_t i = 0; i < v.field_names.size() && i < f.subject_fields.size(); ++i) {
    if (field(v.field_names[i].c_str(), "field_" + std::to_string(i), f.subject_fields[i], 200,
              rects)) {
      actions.edited = true;
    }
    if (i < v.field_errors.size()) reason(v.field_errors[i]);
  }
  if (field("Seed", "seed_field", f.seed, 200, rects, "empty: drawn and logged")) {
    actions.edited = true;
  }
  reason(v.seed_error);
  if (field("Database", "db_field", f.db, wide, rects)) actions.edited = true;
  reason(v.db_error);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Input device");
  ImGui::SameLine(kLabelWidth + ImGui::GetStyle().WindowPadding.x);
  for (std::size_t i = 0; i < v.inputs.size(); ++i) {
    if (i > 0) ImGui::SameLine();
    if (ImGui::RadioButton(v.inputs[i].c_str(), f.input == static_cast<int>(i))) {
      f.input = static_cast<int>(i);
      actions.edited = true;
    }
    recordRect(rects, "input_" + v.inputs[i]);
  }
  reason(v.input_error);
  if (windowRow({"Session window", "full screen on display", "fullscreen", "display",
                 "(0: the first; the subject's monitor)"},
                f.fullscreen, f.display, v.display_error, rects)) {
    actions.edited = true;
  }
  if (windowRow({"Console", "own window on display", "console_window", "console_display",
                 "(the experimenter's monitor; else over the scene, F1 hides it)"},
                f.console_window, f.console_display, v.console_display_error, rects)) {
    actions.edited = true;
  }
  ImGui::Separator();

  ImGui::BeginDisabled(!v.can_start);
  if (ImGui::Button("Start", ImVec2(100, 0)) && v.can_start) actions.start = true;
  ImGui::EndDisabled();
  recordRect(rects, "start");
  ImGui::SameLine();
  if (ImGui::Button("Quit", ImVec2(80, 0))) actions.quit = true;
  recordRect(rects, "quit");
  ImGui::SameLine();
  ImGui::TextWrapped("%s", v.start_hint.c_str());
  if (!v.last_session.empty()) ImGui::TextDisabled("last session: %s", v.last_session.c_str());
  ImGui::End();
}

}  // namespace balance::ui
