// Rendering costs, off-screen (OSMesa, llvmpipe), 1280x720, with baselines in the same
// process so figures can be quoted as ratios on a shared machine:
//   BM_BuildScene      sim state -> draw list (the per-frame CPU work of stage one)
//   BM_Tessellate      draw list -> triangles
//   BM_Render/<msaa>   GL render + glFinish, with and without multisampling
//   BM_ReadPixels      glReadPixels of the frame (render command, screenshots)
//   BM_EncodePng/<lvl> libpng encode of one frame at the given zlib level
//   BM_Baseline        a 1280x720 RGBA memcpy
// Run: build/<dir>/tests/bench/ui_bench
// The frame timing of the windowed loop under Xvfb is measured by `balancelab window
// --bench` (README, "The lab application").

#include <benchmark/benchmark.h>

#include <cstring>
#include <memory>

#include "sim/plant_registry.h"
#include "ui/gl/gl_renderer.h"
#include "ui/image.h"
#include "ui/osmesa_surface.h"
#include "ui/scene.h"

namespace balance::ui {
namespace {

constexpr int kW = 1280, kH = 720;

struct Fixture {
  Fixture() : surface(kW, kH) {}
  OsMesaSurface surface;
  std::unique_ptr<GlRenderer> renderer;
  GlRenderer& get(int samples) {
    if (!renderer || renderer->samples() != samples) {
      renderer.reset();
      renderer = std::make_unique<GlRenderer>(surface.procAddress(), samples);
    }
    return *renderer;
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

sim::State sampleState(const sim::Plant& p) {
  sim::State s = sim::State::Zero(p.stateSize());
  s[0] = -0.3;
  s[1] = -0.08;
  if (p.dof() > 2) s[2] = 0.2;
  return s;
}

// A plant's scene built once at its sample state: what the tessellator and the renderer take.
struct BuiltScene {
  DrawList d;
  View v;
};

BuiltScene builtScene(sim::PlantKind kind) {
  const auto plant = sim::makePlant(kind);
  const Scene scene(*plant, kW, kH);
  BuiltScene b;
  b.v = scene.build(sampleState(*plant), {}, {}, b.d);
  return b;
}

void BM_Baseline(benchmark::State& st) {
  std::vector<std::uint8_t> a(std::size_t(kW) * kH * 4, 1), b(a.size());
  for (auto _ : st) {
    std::memcpy(b.data(), a.data(), a.size());
    benchmark::DoNotOptimize(b.data());
  }
}
BENCHMARK(BM_Baseline);

void BM_BuildScene(benchmark::State& st) {
  const auto plant = sim::makePlant(sim::PlantKind::PendulumCartBeam);
  const Scene scene(*plant, kW, kH);
  const sim::State s = sampleState(*plant);
  DrawList d;
  SceneOverlay o;
  o.message = "trial 4 of 20";
  for (auto _ : st) {
    const View v = scene.build(s, {}, o, d);
    benchmark::DoNotOptimize(d.shapes().data());
    benchmark::DoNotOptimize(v.centre.x);
  }
}
BENCHMARK(BM_BuildScene);

void BM_Tessellate(benchmark::State& st) {
  const BuiltScene b = builtScene(sim::PlantKind::ReactionWheel);
  Mesh m;
  for (auto _ : st) {
    m.clear();
    tessellate(b.d, b.v, m);
    benchmark::DoNotOptimize(m.world.data());
  }
}
BENCHMARK(BM_Tessellate);

void BM_Render(benchmark::State& st) {
  const BuiltScene b = builtScene(sim::PlantKind::PendulumCartBeam);
  GlRenderer& r = fixture().get(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    r.render(b.d, b.v);
    r.finish();
  }
}
BENCHMARK(BM_Render)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_ReadPixels(benchmark::State& st) {
  GlRenderer& r = fixture().get(4);
  for (auto _ : st) {
    Image img = r.readPixels(kW, kH);
    benchmark::DoNotOptimize(img.rgba.data());
  }
}
BENCHMARK(BM_ReadPixels)->Unit(benchmark::kMillisecond);

void BM_EncodePng(benchmark::State& st) {
  const auto plant = sim::makePlant(sim::PlantKind::BallBeam);
  const Scene scene(*plant, kW, kH);
  DrawList d;
  const View v = scene.build(sampleState(*plant), {}, {}, d);
  GlRenderer& r = fixture().get(4);
  r.render(d, v);
  const Image img = r.readPixels(kW, kH);
  for (auto _ : st) writePng("/dev/null", img, static_cast<int>(st.range(0)));
}
BENCHMARK(BM_EncodePng)->Arg(1)->Arg(2)->Arg(6)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace balance::ui

BENCHMARK_MAIN();
