#include "app/figure_options.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli_util.h"
#include "figures/figure.h"

namespace balance::app {

namespace {

struct FileOption {
  const char* option;
  const char* extension;
  figures::FigureFormat format;
  const std::string FigureFiles::*file;
};

constexpr FileOption kOptions[] = {
    {"--png", ".png", figures::FigureFormat::Png, &FigureFiles::png},
    {"--svg", ".svg", figures::FigureFormat::Svg, &FigureFiles::svg},
    {"--pdf", ".pdf", figures::FigureFormat::Pdf, &FigureFiles::pdf},
};

}  // namespace

void checkPngFile(const std::string& path, std::string_view arg) {
  bool png = false;
  try {
    png = figures::formatOf(path) == figures::FigureFormat::Png;
  } catch (const std::invalid_argument&) {
  }
  if (!png) throw UsageError(arg, quoteCut(path) + " does not end in .png");
}

void FigureFiles::addOptions(CLI::App& cmd) {
  cmd.add_option("--png", png, "picture (PNG, 900 x 700 px)");
  cmd.add_option("--svg", svg, "picture (SVG, vector)");
  cmd.add_option("--pdf", pdf, "picture (PDF, vector)");
}

void FigureFiles::check() const {
  for (const auto& o : kOptions) {
    const std::string& f = this->*o.file;
    if (f.empty()) continue;
    bool ok = false;
    try {
      ok = figures::formatOf(f) == o.format;
    } catch (const std::invalid_argument&) {
    }
    if (!ok) {
      throw UsageError(o.option, "'" + f + "' does not end in " + o.extension +
                                     "; name the file *" + o.extension +
                                     " (or use --png/--svg/--pdf for the other formats)");
    }
  }
}

void FigureFiles::write(const figures::Figure& fig) const {
  for (const auto& o : kOptions) {
    const std::string& f = this->*o.file;
    if (f.empty()) continue;
    try {
      fig.save(f);
    } catch (const std::exception& e) {
      throw UsageError(o.option, e.what());
    }
  }
}

void FigureFiles::describe(nlohmann::ordered_json& j) const {
  for (const auto& o : kOptions) {
    const std::string& f = this->*o.file;
    if (!f.empty()) j[o.option + 2] = f;
  }
}

void FigureFiles::print(std::ostream& out) const {
  for (const auto& o : kOptions) {
    const std::string& f = this->*o.file;
    if (!f.empty()) out << "picture: " << f << '\n';
  }
}

}  // namespace balance::app
