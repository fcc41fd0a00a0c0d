// Live plots: the displayed (delayed) state, the input and the mv. The displayed state, not
// the true one, so that a console visible to the subject gives nothing away.

#include <imgui.h>

#include <algorithm>
#include <vector>

#include "ui/panels/panel_window.h"
#include "ui/panels/panels.h"

namespace balance::ui {

void drawLivePlotPanel(const LiveSeries& s) {
  beginPanel("Live plots", ImVec2(rightColumnX(360), kPanelMargin), ImVec2(360, 0));
  std::vector<float> pts;
  const float width = std::max(60.0f, ImGui::GetContentRegionAvail().x);
  for (int c = 0; c < s.channels(); ++c) {
    s.points(c, pts);
    float lo = 0, hi = 0;
    if (!pts.empty()) {
      const auto [mn, mx] = std::minmax_element(pts.begin(), pts.end());
      lo = *mn;
      hi = *mx;
    }
    const float pad = std::max(1e-6f, 0.1f * (hi - lo));
    char label[96];
    std::snprintf(label, sizeof label, "%s %+.4f", s.name(c).c_str(),
                  pts.empty() ? 0.f : pts.back());
    ImGui::PlotLines(("##" + s.name(c)).c_str(), pts.data(), static_cast<int>(pts.size()), 0, label,
                     lo - pad, hi + pad, ImVec2(width, 40));
  }
  ImGui::End();
}

}  // namespace balance::ui
