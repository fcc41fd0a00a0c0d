#pragma once
// Signals against time, one panel per quantity on a shared time axis (a trial's state, input
// and mv), with horizontal limit lines (failure limits) and vertical event marks; and the
// decimation that keeps a million-sample trial a few thousand points without losing its
// peaks.

#include <string>
#include <vector>

#include "figures/page.h"

namespace balance::figures {

struct Series {
  std::string legend;
  std::vector<Point> points;  // (t, value)
  Color color = kBlack;
  bool dashed = false;
};

struct TimePanel {
  std::string y_label;  // with its unit: "x [m]"
  std::vector<Series> series;
  // Horizontal lines (a failure limit and its negative); one more than 4x the largest value
  // would flatten the signal: it is named in the legend ("off scale") instead of drawn.
  std::vector<double> limits;
};

struct TimeMark {
  double t = 0.0;    // s
  std::string kind;  // one colour and one legend entry per kind
};

// Panels stacked on a page of `width` x (panel_height per panel), the time axis [t0, t1]
// labelled "t [s]" on every panel, the title on the first, the marks on all (legend on the
// last). An empty panel list gives one empty panel saying so.
Page timeSeriesPage(const std::string& title, const std::vector<TimePanel>& panels,
                    const std::vector<TimeMark>& marks, double t0, double t1, int width = 1000,
                    int panel_height = 260);

// At most ~2 * buckets points: per bucket of equal time, the first sample, its minimum and
// maximum in time order, so every peak survives. NaN values break the line as in LineLayer.
std::vector<Point> decimate(const std::vector<double>& t, const std::vector<double>& v,
                            std::size_t buckets);

}  // namespace balance::figures
