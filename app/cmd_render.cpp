// balancelab render: PNG frames of a trial as the subject saw it, off-screen (OSMesa).
//
// Phase 1: the trial is described by the simulate options (app/trial_options.h) and played
// by the model subject; `--db DB --trial ID` (a logged trial) follows when data/ has landed.
// Frames are scheduled on sim time, t_i = from + i / fps, and frame i shows
// Simulation::displayedAt(t_i): the plant's state at t_i - visual delay, i.e. exactly what
// the subject's screen showed at t_i.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/size_option.h"
#include "app/trial_options.h"
#include "sim/simulation.h"
#include "ui/gl/gl_renderer.h"
#include "ui/image.h"
#include "ui/osmesa_surface.h"
#include "ui/png_queue.h"
#include "ui/scene.h"

namespace balance::app {

namespace {

struct RenderArgs {
  TrialOptions trial;
  std::string out;
  std::string fps = "60";
  std::string size = "1280x720";
  std::string from = "0";
  std::string to;  // empty: the trial's end
  std::string target;
  std::string message;
  bool json = false;
};

std::optional<ui::TargetZone> parseTarget(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const std::size_t c = text.find(',');
  if (c == std::string::npos) throw UsageError("--target", "give LO,HI (e.g. -0.1,0.1)");
  ui::TargetZone z{parseNumber(text.substr(0, c), "--target"),
                   parseNumber(text.substr(c + 1), "--target")};
  if (!(z.lo < z.hi)) throw UsageError("--target", "LO must be below HI");
  return z;
}

int runRender(const RenderArgs& a) {
  const sim::TrialConfig c = buildTrialConfig(a.trial);
  const double fps = parseNumber(a.fps, "--fps");
  if (fps <= 0 || fps > 1000) throw UsageError("--fps", "must be in (0, 1000] frames per second");
  const PixelSize size = parsePixelSize(a.size, "--size");
  const double from = parseNumber(a.from, "--from");
  if (from < 0) throw UsageError("--from", "must be >= 0 s");
  const double to = a.to.empty() ? c.duration : parseNumber(a.to, "--to");
  if (to < from) throw UsageError("--to", "must not be before --from");
  ui::SceneOverlay overlay;
  overlay.target = parseTarget(a.target);
  overlay.message = a.message;

  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out)) {
    throw UsageError("--out", "cannot create the directory '" + a.out + "'");
  }

  const sim::ResolvedTrial r = sim::resolve(c);
  sim::Simulation s(r.plant, r.spec);
  std::unique_ptr<ui::OsMesaSurface> surface;
  std::unique_ptr<ui::GlRenderer> renderer;
  try {
    surface = std::make_unique<ui::OsMesaSurface>(size.width, size.height);
    renderer = std::make_unique<ui::GlRenderer>(surface->procAddress());
  } catch (const std::exception& e) {
    std::cerr << "balancelab render: cannot render off-screen: " << e.what() << '\n';
    return 1;
  }
  const ui::Scene scene(s.plant(), size.width, size.height);

  const std::string index_path = (fs::path(a.out) / "frames.csv").string();
  std::FILE* index = std::fopen(index_path.c_str(), "w");
  if (index == nullptr) throw UsageError("--out", "cannot write '" + index_path + "'");
  std::fputs("frame,t_s,shown_state_t_s,file\n", index);

  const double end = std::min(to, c.duration);
  const auto started = std::chrono::steady_clock::now();
  double render_s = 0, wait_s = 0;  // rendering; waiting for the PNG worker
  ui::PngQueue pngs;
  std::int64_t frames = 0;
  ui::DrawList list;
  for (;; ++frames) {
    const double t = from + static_cast<double>(frames) / fps;
    if (t > end + 1e-9) break;
    // Advance the physics until sim time t is in the history (or the plant has failed:
    // the trial ends at the fall, so does the recording).
    while (s.time() < t - 1e-12 && s.failure() == nullptr) s.stepModel();
    if (s.failure() != nullptr && t > s.failureTime() + 1e-12) break;
    const auto t0 = std::chrono::steady_clock::now();
    scene.build(s.displayedAt(t), overlay, list);
    renderer->render(list, scene.view());
    surface->present();
    ui::Image img = surface->capture();
    const auto t1 = std::chrono::steady_clock::now();
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(frames));
    try {
      pngs.push((fs::path(a.out) / name).string(), std::move(img));
    } catch (const std::exception& e) {
      std::fclose(index);
      std::cerr << "balancelab render: " << e.what() << '\n';
      return 1;
    }
    const auto t2 = std::chrono::steady_clock::now();
    render_s += std::chrono::duration<double>(t1 - t0).count();
    wait_s += std::chrono::duration<double>(t2 - t1).count();
    std::fprintf(index, "%lld,%.9g,%.9g,%s\n", static_cast<long long>(frames), t,
                 t - c.visual_delay, name);
  }
  try {
    pngs.finish();
  } catch (const std::exception& e) {
    std::fclose(index);
    std::cerr << "balancelab render: " << e.what() << '\n';
    return 1;
  }
  const bool index_ok = std::ferror(index) == 0;
  if (std::fclose(index) != 0 || !index_ok) throw UsageError("--out", "writing frames.csv failed");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  nlohmann::ordered_json j;
  j["frames"] = frames;
  j["fps"] = fps;
  j["width"] = size.width;
  j["height"] = size.height;
  j["from_s"] = from;
  j["to_s"] = frames > 0 ? from + static_cast<double>(frames - 1) / fps : from;
  j["visual_delay_s"] = c.visual_delay;
  j["outcome"] = s.failure() != nullptr ? "fell" : "survived";
  j["survived_s"] = s.failure() != nullptr ? s.failureTime() : s.time();
  j["msaa_samples"] = renderer->samples();
  j["render_ms_per_frame"] = frames > 0 ? 1e3 * render_s / frames : 0.0;
  j["png_wait_ms_per_frame"] = frames > 0 ? 1e3 * wait_s / frames : 0.0;
  j["wall_s"] = wall;
  j["out"] = a.out;
  if (a.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "rendered " << frames << " frames (" << size.width << "x" << size.height << ", "
              << fps << " fps of sim time, visual delay " << c.visual_delay << " s) into "
              << a.out << "/\n"
              << "per frame: render + read-back " << j["render_ms_per_frame"].get<double>()
              << " ms, waiting for the PNG writer " << j["png_wait_ms_per_frame"].get<double>()
              << " ms\n";
  }
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = root.add_subcommand(
      "render", "Write PNG frames of a trial as the subject saw it (with its visual delay), "
                "off-screen; frames are scheduled on sim time");
  addTrialOptions(*cmd, args->trial);
  cmd->add_option("--out", args->out, "directory for frame_NNNNNN.png and frames.csv")->required();
  cmd->add_option("--fps", args->fps, "frames per second of sim time")->capture_default_str();
  cmd->add_option("--size", args->size, "frame size WxH (px)")->capture_default_str();
  cmd->add_option("--from", args->from, "first frame's sim time (s)")->capture_default_str();
  cmd->add_option("--to", args->to, "last frame's sim time (s; default: the trial's end)");
  cmd->add_option("--target", args->target,
                  "draw a target zone LO,HI (m along the beam or track; rad for the reaction wheel)");
  cmd->add_option("--message", args->message, "a message shown at the top of every frame");
  cmd->add_flag("--json", args->json, "print one JSON object instead of the summary");
  cmd->callback([args, &exit_code] { exit_code = runRender(*args); });
}

}  // namespace balance::app
