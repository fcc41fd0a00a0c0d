// balancelab render: PNG frames of a trial as the subject saw it, off-screen (OSMesa), and
// with --video an MP4 of them (H.264 by Debian's ffmpeg binary, from the PNG frames: the
// frames come from lab::FrameRenderer unchanged, and the encoder is a program every lab
// machine has, not a library API to track; see docs/lab.md).
//
// The trial is described by the simulate options (app/trial_options.h) and played by the
// model subject, or it is a logged trial (`--db DB --trial ID`) re-simulated from the
// database. Frames are scheduled on sim time (lab/frame_renderer.h): frame i at
// t_i = from + i / fps shows the plant's state at t_i - visual delay, exactly what the
// subject's screen showed at t_i.

#include <sys/wait.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "app/cli_util.h"
#include "app/commands.h"
#include "app/progress_line.h"
#include "app/size_option.h"
#include "app/trial_options.h"
#include "data/atomic_file.h"
#include "data/trial_config_json.h"
#include "data/trial_reader.h"
#include "lab/frame_renderer.h"
#include "lab/target_zone.h"
#include "protocols/protocol_parser.h"
#include "sim/simulation.h"
#include "sim/trial_runner.h"
#include "ui/scene.h"

namespace balance::app {

namespace {

struct RenderArgs {
  TrialOptions trial;
  std::string out;
  std::string video;  // FILE.mp4
  std::string fps = "60";
  std::string size = "1280x720";
  std::string from = "0";
  std::string to;  // empty: the trial's end
  std::string target;
  std::string message;
  std::string db;  // a logged trial: --db DB --trial ID
  std::string trial_id;
  bool trial_options_given = false;
  bool json = false;
};

// --target LO,HI, or "none" (a logged trial's own zone is not drawn).
std::optional<ui::TargetZone> parseTarget(const std::string& text) {
  if (text.empty() || text == "none") return std::nullopt;
  const std::size_t c = text.find(',');
  if (c == std::string::npos) throw UsageError("--target", "give LO,HI (e.g. -0.1,0.1) or none");
  ui::TargetZone z{parseNumber(text.substr(0, c), "--target"),
                   parseNumber(text.substr(c + 1), "--target")};
  if (!(z.lo < z.hi)) throw UsageError("--target", "LO must be below HI");
  return z;
}

// What is rendered: a trial described by options (model subject), or a logged trial
// re-simulated from the database (data/replay.h's drives: the model subject with the
// logged seed, or the logged input u step by step).
struct Source {
  sim::TrialConfig config;
  std::int64_t trial_id = 0;  // 0: from options
  std::string outcome_logged;
  std::optional<ui::TargetZone> target;  // the protocol's zone, as the subject saw it
};

// A logged trial's target zone: its session's stored protocol, parsed again, gives the
// trial's condition and so its hold criterion. A protocol that no longer parses (stored by
// another version) or has lost the condition is said on stderr, not passed over.
std::optional<ui::TargetZone> loggedTarget(data::TrialReader& reader, const data::TrialRecord& t,
                                           const sim::Plant& plant) {
  const std::optional<data::SessionRecord> s = reader.session(t.session_id);
  // Only `run` sessions have a protocol file; simulate and window sessions keep their command
  // line in protocol_text, with no protocol_path.
  if (!s || s->protocol_path.empty() || s->protocol_text.empty()) return std::nullopt;
  const protocols::ProtocolLoad load = protocols::parseProtocol(s->protocol_text, s->protocol_path);
  const char* no_zone = "balancelab render: no target zone drawn: ";
  if (!load.protocol) {
    std::cerr << no_zone << "the session's stored protocol does not parse here ("
              << (load.diagnostics.empty()
                      ? std::string("?")
                      : protocols::formatDiagnostic(s->protocol_path, load.diagnostics.front()))
              << "); give --target LO,HI to draw one\n";
    return std::nullopt;
  }
  const protocols::TrialSpec* spec =
      lab::loggedTrialSpec(*load.protocol, t.block, t.condition_name);
  if (spec == nullptr) {
    std::cerr << no_zone << "block " << t.block << " of the stored protocol has no condition '"
              << t.condition_name << "'; give --target LO,HI to draw one\n";
    return std::nullopt;
  }
  return lab::targetZoneOf(*spec, plant);
}

// Draws the frames each step makes due.
struct FramesSink : sim::StepSink {
  lab::FrameRenderer& frames;
  ProgressLine& progress;
  std::int64_t total;
  FramesSink(lab::FrameRenderer& f, ProgressLine& p, std::int64_t n)
      : frames(f), progress(p), total(n) {}
  void onStep(const sim::Simulation& s, const sim::StepRecord&) override {
    frames.renderDue(s);
    progress.update(frames.frames(), total);
  }
};

// 'text' for a POSIX shell.
std::string shellQuoted(const std::string& text) {
  std::string q = "'";
  for (const char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The folder the frames of a --video without --out go to: beside the video, removed after.
std::string framesFolderFor(const std::string& video) {
  std::string t = video + ".frames-XXXXXX";
  if (::mkdtemp(t.data()) == nullptr) {
    throw data::ExportError("cannot write '" + video + "': " + std::strerror(errno));
  }
  return t;
}

// The PNG frames in `dir` as an H.264 MP4 at `fps` (each frame one 1/fps of sim time), written
// under a temporary name and renamed when ffmpeg succeeded. Throws data::ExportError.
void encodeVideo(const std::string& dir, double fps, const std::string& video) {
  data::AtomicFile out(video);
  const std::string temp = out.handOverPath();
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.17g", fps);
  // yuv420p (what every player decodes) needs even sizes: pad by one pixel if odd.
  const std::string cmd = "ffmpeg -nostdin -hide_banner -loglevel error -y -framerate " +
                          std::string(rate) + " -start_number 0 -i " +
                          shellQuoted(dir + "/frame_%06d.png") +
                          " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -preset veryfast "
                          "-crf 18 -pix_fmt yuv420p -movflags +faststart -f mp4 " +
                          shellQuoted(temp) + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr)
    throw data::ExportError("cannot run ffmpeg: " + std::string(std::strerror(errno)));
  std::string said;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) said += buf;
  const int status = ::pclose(p);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 127) {
    throw data::ExportError("cannot write '" + video +
                            "': ffmpeg is not installed (Debian: apt-get install ffmpeg)");
  }
  if (code != 0) {
    const std::string first = said.substr(0, said.find('\n'));
    throw data::ExportError("writing '" + video + "' failed (ffmpeg: " +
                            (first.empty() ? "exit " + std::to_string(code) : first) + ")");
  }
  out.commit();
}

int runRender(const RenderArgs& a) {
  const bool from_db = !a.db.empty() || !a.trial_id.empty();
  if (from_db && (a.db.empty() || a.trial_id.empty())) {
    throw UsageError(a.db.empty() ? "--db" : "--trial",
                     "give both --db DB and --trial ID to render a logged trial");
  }
  if (from_db && a.trial_options_given) {
    throw UsageError("--db",
                     "a logged trial's physics comes from the database: drop the trial "
                     "options (--plant, --model, --tau, ...)");
  }
  if (a.out.empty() && a.video.empty()) {
    throw UsageError("--out",
                     "give the folder for the frames (--out DIR), a video (--video "
                     "FILE.mp4), or both");
  }
  if (!a.video.empty() &&
      (a.video.size() < 4 || a.video.compare(a.video.size() - 4, 4, ".mp4") != 0)) {
    throw UsageError("--video", quoteCut(a.video) + " does not end in .mp4");
  }
  const double fps = parseNumber(a.fps, "--fps");
  if (fps <= 0 || fps > 1000) throw UsageError("--fps", "must be in (0, 1000] frames per second");
  const PixelSize size = parsePixelSize(a.size, "--size");
  const double from = parseNumber(a.from, "--from");
  if (from < 0) throw UsageError("--from", "must be >= 0 s");

  Source src;
  std::unique_ptr<data::TrialReader> reader;
  if (from_db) {
    src.trial_id = static_cast<std::int64_t>(parseCount(a.trial_id, "--trial"));
    reader = std::make_unique<data::TrialReader>(a.db);
    const std::optional<data::TrialRecord> t = reader->trial(src.trial_id);
    if (!t) {
      throw UsageError("--trial", "no trial " + a.trial_id + " in " + a.db +
                                      " (`balancelab export " + a.db + "` lists the trials)");
    }
    src.config = data::trialConfigFromJson(t->config_json);
    src.outcome_logged = t->outcome.value_or(t->status);
  } else {
    src.config = buildTrialConfig(a.trial);
  }
  const sim::TrialConfig& c = src.config;
  const double to = a.to.empty() ? c.duration : parseNumber(a.to, "--to");
  if (to < from) throw UsageError("--to", "must not be before --from");
  lab::FrameRendererOptions fo;
  fo.width = size.width;
  fo.height = size.height;
  fo.fps = fps;
  fo.from = from;
  fo.to = std::min(to, c.duration);
  fo.overlay.message = a.message;

  const sim::ResolvedTrial r = sim::resolve(c);
  sim::Simulation s(r.plant, r.spec);
  if (!a.target.empty()) {
    fo.overlay.target = parseTarget(a.target);
  } else if (from_db) {
    fo.overlay.target = loggedTarget(*reader, *reader->trial(src.trial_id), s.plant());
  }
  // Without --out the frames of a video go to a temporary folder beside it, removed after.
  const std::string frames_dir = a.out.empty() ? framesFolderFor(a.video) : a.out;
  struct RemoveFolder {
    std::string dir;
    ~RemoveFolder() {
      std::error_code ec;
      if (!dir.empty()) std::filesystem::remove_all(dir, ec);
    }
  } remove_frames{a.out.empty() ? frames_dir : std::string()};
  std::unique_ptr<lab::FrameRenderer> frames;
  try {
    frames = std::make_unique<lab::FrameRenderer>(s.plant(), frames_dir, fo);
  } catch (const lab::FrameDirError& e) {
    throw UsageError("--out", e.what());
  } catch (const std::exception& e) {
    std::cerr << "balancelab render: cannot render off-screen: " << e.what() << '\n';
    return 1;
  }

  const auto started = std::chrono::steady_clock::now();
  const auto expected = static_cast<std::int64_t>(std::floor((fo.to - from) * fps)) + 1;
  ProgressLine progress("balancelab render", "frames");
  try {
    frames->renderDue(s);
    sim::TrialRun run(s, sim::stepsToReach(fo.to, c.dt));
    if (from_db) {
      // The logged trial step by step: the model subject again (its logged seed), or the
      // logged input. A missing sample (queue overflow) ends the pictures there.
      std::string gap;
      reader->forEachSample(src.trial_id, [&](const data::StoredSample& x) {
        if (!gap.empty() || s.stepIndex() > fo.to / c.dt + 1) return;
        if (x.step != s.stepIndex() && !c.model_subject) {
          gap = "the input of step " + std::to_string(s.stepIndex()) + " was not logged";
          return;
        }
        while (s.stepIndex() <= x.step) {
          run.stepOnce({x.input});
          frames->renderDue(s);
          progress.update(frames->frames(), expected);
        }
      });
      if (!gap.empty()) std::cerr << "balancelab render: " << gap << ": frames end there\n";
    } else {
      FramesSink sink{*frames, progress, expected};
      run.runToEnd(sink);
    }
    frames->finish();
  } catch (const std::exception& e) {
    std::cerr << "balancelab render: " << e.what() << '\n';
    return 1;
  }
  progress.finish();
  if (!a.video.empty()) encodeVideo(frames_dir, fps, a.video);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::int64_t n = frames->frames();

  nlohmann::ordered_json j;
  if (from_db) {
    j["db"] = a.db;
    j["trial"] = src.trial_id;
    j["outcome_logged"] = src.outcome_logged;
  }
  j["frames"] = n;
  j["fps"] = fps;
  j["width"] = size.width;
  j["height"] = size.height;
  j["from_s"] = from;
  j["to_s"] = n > 0 ? frames->lastFrameTime() : from;
  j["visual_delay_s"] = c.visual_delay;
  j["target"] = fo.overlay.target
                    ? nlohmann::json::array({fo.overlay.target->lo, fo.overlay.target->hi})
                    : nlohmann::json(nullptr);
  j["outcome"] = s.failure() != nullptr ? "fell" : "survived";
  j["survived_s"] = s.failure() != nullptr ? s.failureTime() : s.time();
  j["msaa_samples"] = frames->msaaSamples();
  j["render_ms_per_frame"] = n > 0 ? 1e3 * frames->renderSeconds() / n : 0.0;
  j["png_wait_ms_per_frame"] = n > 0 ? 1e3 * frames->pngWaitSeconds() / n : 0.0;
  j["wall_s"] = wall;
  j["out"] = a.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.out);
  j["video"] = a.video.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.video);
  if (a.json) {
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << "rendered " << n << " frames (" << size.width << "x" << size.height << ", " << fps
              << " fps of sim time, visual delay " << c.visual_delay << " s"
              << (from_db ? ", trial " + std::to_string(src.trial_id) + " of " + a.db : "")
              << ") into " << (a.out.empty() ? a.video : a.out + "/")
              << (!a.out.empty() && !a.video.empty() ? " and " + a.video : "") << "\n"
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
      "render",
      "Write PNG frames of a trial as the subject saw it (with its visual delay), "
      "off-screen; frames are scheduled on sim time");
  addTrialOptions(*cmd, args->trial);
  cmd->add_option("--out", args->out, "directory for frame_NNNNNN.png and frames.csv");
  cmd->add_option("--video", args->video,
                  "an H.264 video FILE.mp4 of the frames at --fps (sim time = video time; "
                  "encoded by ffmpeg)");
  cmd->add_option("--fps", args->fps, "frames per second of sim time")->capture_default_str();
  cmd->add_option("--size", args->size, "frame size WxH (px)")->capture_default_str();
  cmd->add_option("--from", args->from, "first frame's sim time (s)")->capture_default_str();
  cmd->add_option("--to", args->to, "last frame's sim time (s; default: the trial's end)");
  cmd->add_option("--target", args->target,
                  "draw a target zone LO,HI (m along the beam or track; rad for the reaction "
                  "wheel); a logged trial draws its protocol's zone unless given (none: no zone)");
  cmd->add_option("--message", args->message, "a message shown at the top of every frame");
  cmd->add_option("--db", args->db, "a trial database: render a logged trial (with --trial)");
  cmd->add_option("--trial", args->trial_id, "the logged trial's id (with --db)");
  cmd->add_flag("--json", args->json, "print one JSON object instead of the summary");
  cmd->callback([args, cmd, &exit_code] {
    // Any option but render's own describes a trial (app/trial_options.h).
    static const std::set<std::string> own{"--out",  "--video", "--fps",    "--size",
                                           "--from", "--to",    "--target", "--message",
                                           "--db",   "--trial", "--json",   "--help"};
    for (const CLI::Option* o : cmd->get_options()) {
      if (o->count() > 0 && own.count(o->get_name()) == 0) args->trial_options_given = true;
    }
    exit_code = runRender(*args);
  });
}

}  // namespace balance::app
