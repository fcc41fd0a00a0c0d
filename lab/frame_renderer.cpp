#include "lab/frame_renderer.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "data/table_writer.h"
#include "ui/image.h"

namespace balance::lab {

namespace {
constexpr double kTimeSlack = 1e-12;  // s: a frame exactly on a step's time is due at that step
}

FrameRenderer::FrameRenderer(const sim::Plant& plant, std::string dir, FrameRendererOptions options)
    : dir_(std::move(dir)), opt_(std::move(options)) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw FrameDirError("cannot create the directory '" + dir_ + "'");
  }
  surface_ = std::make_unique<ui::OsMesaSurface>(opt_.width, opt_.height);
  renderer_ = std::make_unique<ui::GlRenderer>(surface_->procAddress());
  scene_ = std::make_unique<ui::Scene>(plant, opt_.width, opt_.height);
  try {
    index_ = std::make_unique<data::TableWriter>(
        (fs::path(dir_) / "frames.csv").string(), data::TableFormat::Csv,
        std::vector<std::string>{"frame", "t_s", "shown_state_t_s", "file"});
  } catch (const data::ExportError& e) {
    throw FrameDirError(e.what());
  }
}

FrameRenderer::~FrameRenderer() = default;

double FrameRenderer::frameTime(std::int64_t i) const {
  return opt_.from + static_cast<double>(i) / opt_.fps;
}

double FrameRenderer::lastFrameTime() const {
  return frames_ > 0 ? frameTime(frames_ - 1) : -1.0;
}

void FrameRenderer::renderDue(const sim::Simulation& s) {
  namespace fs = std::filesystem;
  // The camera reads every step (its history is shorter than a frame period at low fps).
  if (!camera_) camera_.emplace(s, scene_->cameraRate());
  camera_->follow(s);
  for (;;) {
    const double t = frameTime(frames_);
    if (t > opt_.to + 1e-9 || t > s.time() + kTimeSlack) return;
    if (s.failure() != nullptr && t > s.failureTime() + kTimeSlack) return;
    const auto t0 = std::chrono::steady_clock::now();
    const sim::Simulation::Shown shown = s.shownAt(t);
    const ui::View view = scene_->build(shown.state, camera_->aimAt(s, t), opt_.overlay, list_);
    renderer_->render(list_, view);
    surface_->present();
    ui::Image img = surface_->capture();
    const auto t1 = std::chrono::steady_clock::now();
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(frames_));
    pngs_.push((fs::path(dir_) / name).string(), std::move(img));
    const auto t2 = std::chrono::steady_clock::now();
    render_s_ += std::chrono::duration<double>(t1 - t0).count();
    wait_s_ += std::chrono::duration<double>(t2 - t1).count();
    index_->integer(frames_);
    index_->number(t, 9);
    index_->number(shown.t, 9);
    index_->text(name);
    index_->endRow();
    ++frames_;
  }
}

void FrameRenderer::finish() {
  pngs_.finish();
  if (index_ == nullptr) return;
  const std::unique_ptr<data::TableWriter> index = std::move(index_);
  index->close();  // throws data::ExportError, a std::runtime_error
}

}  // namespace balance::lab
