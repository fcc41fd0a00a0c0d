// The subject's input device: is it there, what does it read.

#include <imgui.h>

#include <algorithm>

#include "ui/panels/panel_window.h"
#include "ui/panels/panels.h"

namespace balance::ui {

void drawDevicePanel(const DeviceView& d, float top) {
  beginPanel("Device", ImVec2(kPanelMargin, top), ImVec2(340, 0));
  ImGui::Text("%s: %s", d.kind.c_str(), d.name.empty() ? "-" : d.name.c_str());
  if (!d.id.empty()) ImGui::TextDisabled("id %s", d.id.c_str());
  const bool lost = d.state == "lost";
  ImGui::TextColored(lost ? ImVec4(1, 0.35f, 0.3f, 1) : ImVec4(0.5f, 0.9f, 0.5f, 1), "state: %s",
                     d.state.c_str());
  ImGui::ProgressBar(static_cast<float>(0.5 * (d.input + 1.0)),
                     ImVec2(std::max(60.0f, ImGui::GetContentRegionAvail().x), 0), "");
  ImGui::Text("input u = %+.3f", d.input);
  for (const std::string& line : d.log) ImGui::TextUnformatted(line.c_str());
  ImGui::End();
}

}  // namespace balance::ui
