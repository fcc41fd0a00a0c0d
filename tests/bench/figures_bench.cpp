// Figures (figures/): the cost of a 200 x 200-point stability chart as PNG, SVG and PDF,
// against writing the same PNG's pixels alone (image::writePng), in the same run.
//
//   BM_WritePixels     the PNG writer alone on the chart's 900 x 700 pixels (baseline)
//   BM_Render          drawing the chart with cairo into pixels
//   BM_ChartFile/<f>   drawing and writing the file: 0 = PNG, 1 = SVG, 2 = PDF

#include <benchmark/benchmark.h>

#include <string>

#include "figures/stability_figures.h"
#include "image/png_io.h"

namespace balance::figures {
namespace {

constexpr int kPoints = 200;

// A chart over paper 001 Fig. 3's window with three regions and a curved boundary, like
// docs/chart-stick.png.
const sim::ChartResult& chart() {
  static const sim::ChartResult r = [] {
    sim::ChartResult c;
    c.x_n = c.y_n = kPoints;
    for (int j = 0; j < kPoints; ++j) {
      for (int i = 0; i < kPoints; ++i) {
        sim::ChartCell cell;
        cell.x = 0.75 + 1.0 * i / (kPoints - 1);
        cell.y = 0.2 * j / (kPoints - 1);
        const double u = (cell.x - 0.75), v = cell.y / 0.2;
        cell.unstable = cell.x < 0.981 ? 1 : (v > 0.3 + 0.5 * u * u ? 2 : 0);
        c.cells.push_back(cell);
      }
    }
    return c;
  }();
  return r;
}

const PictureLabels kLabels{"stick-cart, tau = 0.05 s", "P [N/rad]", "D [N s/rad]"};

void BM_WritePixels(benchmark::State& st) {
  const image::Image img = stabilityChartFigure(chart(), {}, kLabels).render().image;
  for (auto _ : st) image::writePng("/dev/null", img, image::kCompactPngLevel);
}
BENCHMARK(BM_WritePixels)->Unit(benchmark::kMillisecond);

void BM_Render(benchmark::State& st) {
  for (auto _ : st) {
    const Rendered r = stabilityChartFigure(chart(), {}, kLabels).render();
    benchmark::DoNotOptimize(r.image.rgba.data());
  }
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond);

void BM_ChartFile(benchmark::State& st) {
  const char* ext[] = {".png", ".svg", ".pdf"};
  const std::string path = "/tmp/figures_bench" + std::string(ext[st.range(0)]);
  for (auto _ : st) stabilityChartFigure(chart(), {}, kLabels).save(path);
}
BENCHMARK(BM_ChartFile)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace balance::figures

BENCHMARK_MAIN();
