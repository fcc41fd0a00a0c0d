#pragma once
// A plant's parameters declared once, in one table per plant: the name (as in the papers), the
// Params member, the unit, the meaning and source, and the range an override must respect.
// The plant's params() (catalog, exported columns) and the registry's overrides
// (`--param name=value`, sim/plant_registry.cpp) both read that table, so a parameter cannot
// be listed in one and missing from the other.

#include <span>
#include <string_view>
#include <vector>

#include "sim/plant.h"

namespace balance::sim {

template <class P>
struct ParamField {
  std::string_view name;
  double P::*member;
  std::string_view unit;  // SI
  std::string_view doc;   // meaning and source
  bool positive = true;   // an override must be > 0 (masses, lengths, limits); else >= 0
};

// The table's parameters with the values of `p`, in the table's order.
template <class P>
std::vector<ParamInfo> paramInfos(std::span<const ParamField<P>> fields, const P& p) {
  std::vector<ParamInfo> out;
  out.reserve(fields.size());
  for (const ParamField<P>& f : fields) out.push_back({f.name, f.unit, f.doc, p.*(f.member)});
  return out;
}

}  // namespace balance::sim
