// Frame timing: the numbers that say whether the display kept up.

#include <imgui.h>

#include <algorithm>

#include "ui/panels/panel_window.h"
#include "ui/panels/panels.h"

namespace balance::ui {

void drawFrameTimingPanel(const TimingView& t, float top) {
  beginPanel("Frame timing", ImVec2(kPanelMargin, top), ImVec2(340, 200));
  ImGui::Text("period %.2f ms, %s", t.period_ms, t.vsync ? "vsync" : "no vsync: paced by the app");
  ImGui::Text("frames %lld, dropped %lld (> 1.5 periods)", static_cast<long long>(t.frames),
              static_cast<long long>(t.dropped));
  ImGui::Text("last interval %.2f ms", t.last_interval_ms);
  ImGui::Text("start to present %.2f ms", t.lead_ms);
  ImGui::Text("loop CPU/frame p50 %.2f, p99 %.2f ms", t.cpu_p50_ms, t.cpu_p99_ms);
  if (t.resyncs > 0) ImGui::Text("physics re-syncs after stalls: %d", t.resyncs);
  if (!t.recent_intervals_ms.empty()) {
    ImGui::PlotLines("##intervals", t.recent_intervals_ms.data(),
                     static_cast<int>(t.recent_intervals_ms.size()), 0, "intervals (ms)", 0.0f,
                     static_cast<float>(3.0 * t.period_ms),
                     ImVec2(std::max(60.0f, ImGui::GetContentRegionAvail().x), 60));
  }
  ImGui::End();
}

}  // namespace balance::ui
