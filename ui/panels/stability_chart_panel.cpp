// The stability chart of the current condition with the subject's identified points (issue
// 12): cells shaded by their unstable-root count (stable darkest, as the figures' charts),
// each trial's point with its 95 % region (the two gains' bootstrap intervals as a box), the
// newest point ringed. Drawn from the view the identification thread last finished.

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "ui/panels/panel_window.h"
#include "ui/panels/panels.h"

namespace balance::ui {

void drawStabilityChartPanel(const StabilityChartView& v) {
  beginPanel("Stability chart", ImVec2(rightColumnX(360), 330), ImVec2(360, 360));
  if (!v.title.empty()) ImGui::TextUnformatted(v.title.c_str());
  if (!v.status.empty()) ImGui::TextWrapped("%s", v.status.c_str());
  if (v.nx == 0 || v.ny == 0) {
    if (v.status.empty()) ImGui::TextUnformatted("after the first trial: its identified gains");
    ImGui::End();
    return;
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float margin = 44.0f;  // px left of and below the plot, for the axis labels
  const float w = std::max(60.0f, avail.x - margin), h = std::max(60.0f, avail.y - margin);
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const ImVec2 p0(o.x + margin, o.y), p1(o.x + margin + w, o.y + h);
  ImDrawList* d = ImGui::GetWindowDrawList();
  const auto sx = [&](double x) {
    return p0.x + static_cast<float>((x - v.x_lo) / (v.x_hi - v.x_lo)) * w;
  };
  const auto sy = [&](double y) {
    return p1.y - static_cast<float>((y - v.y_lo) / (v.y_hi - v.y_lo)) * h;
  };
  // Each grid point's cell is centred on it (the grid includes both ends), clipped to the plot.
  const float cw = w / static_cast<float>(std::max(1, v.nx - 1));
  const float ch = h / static_cast<float>(std::max(1, v.ny - 1));
  d->PushClipRect(p0, p1, true);
  // One rectangle per run of equal cells along a row (a few per row, not nx): the panel is
  // drawn every frame.
  const auto colour = [](int u) {
    // stable dark green; one, two, more unstable roots lighter greys
    return u == 0   ? IM_COL32(40, 120, 60, 255)
           : u == 1 ? IM_COL32(200, 200, 200, 255)
           : u == 2 ? IM_COL32(170, 170, 170, 255)
                    : IM_COL32(140, 140, 140, 255);
  };
  for (int j = 0; j < v.ny; ++j) {
    const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(v.nx);
    for (int i = 0; i < v.nx;) {
      const ImU32 c = colour(v.unstable[row + static_cast<std::size_t>(i)]);
      int end = i + 1;
      while (end < v.nx && colour(v.unstable[row + static_cast<std::size_t>(end)]) == c) ++end;
      const float x0 = p0.x + (static_cast<float>(i) - 0.5f) * cw;
      const float x1 = p0.x + (static_cast<float>(end) - 0.5f) * cw;
      const float y = p1.y - (static_cast<float>(j) + 0.5f) * ch;
      d->AddRectFilled(ImVec2(x0, y), ImVec2(x1, y + ch + 0.5f), c);
      i = end;
    }
  }
  d->PopClipRect();
  d->AddRect(p0, p1, IM_COL32(0, 0, 0, 255));
  for (std::size_t k = 0; k < v.points.size(); ++k) {
    const ChartPointView& p = v.points[k];
    if (std::isfinite(p.x_lo) && std::isfinite(p.y_lo)) {
      d->AddRect(ImVec2(sx(p.x_lo), sy(p.y_hi)), ImVec2(sx(p.x_hi), sy(p.y_lo)),
                 IM_COL32(30, 60, 200, 255));
    }
    const ImVec2 c(sx(p.x), sy(p.y));
    d->AddCircleFilled(c, 3.5f, IM_COL32(30, 60, 200, 255));
    if (k + 1 == v.points.size()) d->AddCircle(c, 7.0f, IM_COL32(220, 30, 30, 255), 0, 2.0f);
  }
  char b[48];
  std::snprintf(b, sizeof b, "%.3g", v.x_lo);
  d->AddText(ImVec2(p0.x, p1.y + 2), IM_COL32(255, 255, 255, 255), b);
  std::snprintf(b, sizeof b, "%.3g", v.x_hi);
  d->AddText(ImVec2(p1.x - ImGui::CalcTextSize(b).x, p1.y + 2), IM_COL32(255, 255, 255, 255), b);
  d->AddText(ImVec2(p0.x + 0.5f * w - 0.5f * ImGui::CalcTextSize(v.x_label.c_str()).x, p1.y + 18),
             IM_COL32(255, 255, 255, 255), v.x_label.c_str());
  std::snprintf(b, sizeof b, "%.3g", v.y_hi);
  d->AddText(ImVec2(o.x, p0.y), IM_COL32(255, 255, 255, 255), b);
  std::snprintf(b, sizeof b, "%.3g", v.y_lo);
  d->AddText(ImVec2(o.x, p1.y - 14), IM_COL32(255, 255, 255, 255), b);
  d->AddText(ImVec2(o.x, p0.y + 0.5f * h), IM_COL32(255, 255, 255, 255), v.y_label.c_str());
  ImGui::Dummy(ImVec2(w + margin, h + margin));
  ImGui::End();
}

}  // namespace balance::ui
