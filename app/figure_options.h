#pragma once
// --png, --svg and --pdf of the analysis commands that draw a figure: each names a file of
// that format (any or all of them may be given). The extensions are checked before the
// computation, so a wrong one fails at once and not after a long chart.

#include <iosfwd>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace CLI {
class App;
}

namespace balance::figures {
class Figure;
}

namespace balance::app {

struct FigureFiles {
  std::string png, svg, pdf;

  void addOptions(CLI::App& cmd);
  bool any() const { return !png.empty() || !svg.empty() || !pdf.empty(); }
  // Throws UsageError naming the option whose file does not end in its format's extension.
  void check() const;
  // Writes every file given. Throws UsageError naming the option if one cannot be written.
  void write(const figures::Figure& f) const;
  // "png", "svg", "pdf": the files given.
  void describe(nlohmann::ordered_json& j) const;
  // One "picture: FILE" line per file given.
  void print(std::ostream& out) const;
};

// A command's one PNG picture (`arg`, e.g. --png): throws UsageError unless `path` ends in .png.
void checkPngFile(const std::string& path, std::string_view arg);

}  // namespace balance::app
