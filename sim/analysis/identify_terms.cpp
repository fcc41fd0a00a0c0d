// The controller models by name and the gains they fit, in the papers' names (sim/gains.h).

#include <cstdlib>
#include <string>

#include "sim/analysis/identify_fit.h"
#include "sim/enum_names.h"
#include "sim/gains.h"
#include "sim/spec_error.h"

namespace balance::sim {

ControllerModel parseControllerModel(std::string_view text) {
  ControllerModel m;
  if (text == "pd") return m;
  if (text == "pda") {
    m.form = ControllerForm::PDA;
    return m;
  }
  if (text == "pd-lag") {
    m.form = ControllerForm::PDLag;
    return m;
  }
  if (text.rfind("gamma:", 0) == 0) {
    const std::string n(text.substr(6));
    char* end = nullptr;
    const long v = std::strtol(n.c_str(), &end, 10);
    if (!n.empty() && end != nullptr && *end == '\0' && v >= 1 && v <= 1000) {
      m.form = ControllerForm::Gamma;
      m.gamma_n = static_cast<int>(v);
      return m;
    }
  }
  throw SpecError("unknown controller model '" + std::string(text) +
                  "'; accepted: pd, pda, pd-lag, gamma:N with N an integer from 1 to 1000");
}

std::string formatControllerModel(const ControllerModel& m) {
  static constexpr std::string_view kNames[] = {"pd", "pda", "pd-lag", "gamma"};
  const std::string name(enumName(m.form, kNames));
  return m.form == ControllerForm::Gamma ? name + ":" + std::to_string(m.gamma_n) : name;
}

namespace identify_detail {

std::vector<Term> resolveTerms(const Plant& plant, Actuation a, const IdentifyOptions& o) {
  const std::vector<GainInfo> table = gainTable(plant, a);
  std::vector<Term> terms;
  const auto add = [&](const GainInfo& g) {
    for (const Term& t : terms) {
      if (t.coordinate == g.coordinate && t.order == g.order) {
        throw SpecError("gain " + g.name + " given twice (also as " + t.name + ")");
      }
    }
    terms.push_back({g.name, g.unit, g.coordinate, g.order, g.scale});
  };
  if (o.gains.empty()) {
    for (const GainInfo& g : table) {
      if (!g.alias) add(g);
    }
  }
  for (const std::string& name : o.gains) add(gainNamed(table, name));
  if (terms.empty()) throw SpecError("no gain to identify");
  if (o.model.form == ControllerForm::PDA) {
    // One acceleration gain per fed-back coordinate: "A" + its name ("A" alone for the
    // stick's angle, whose P and D are plain P and D in paper 001).
    const std::size_t n = terms.size();
    for (std::size_t j = 0; j < n; ++j) {
      bool seen = false;
      for (std::size_t i = 0; i < j; ++i) seen = seen || terms[i].coordinate == terms[j].coordinate;
      if (seen) continue;
      const Term& t = terms[j];
      const bool plain = t.name == "P" || t.name == "D";
      const std::string coord(plant.coordinates()[t.coordinate].name);
      std::string unit = "(" + t.unit + ") s" + (t.order == 0 ? "^2" : "");
      std::string name =
          plain ? "A" : std::string(t.name[0] == 'p' || t.name[0] == 'd' ? "a" : "A") + coord;
      terms.push_back({name, unit, t.coordinate, 2, t.scale});
    }
  }
  return terms;
}

}  // namespace identify_detail

}  // namespace balance::sim
