#include "lab/target_zone.h"

namespace balance::lab {

std::optional<ui::TargetZone> targetZoneOf(const protocols::TrialSpec& spec,
                                           const sim::Plant& plant) {
  if (spec.success.mode != protocols::SuccessCriterion::Mode::Hold) return std::nullopt;
  const std::string first = plant.stateName(0);
  for (const auto& [name, bound] : spec.success.within) {
    if (name == first) return ui::TargetZone{-bound, bound};
  }
  return std::nullopt;
}

const protocols::TrialSpec* loggedTrialSpec(const protocols::Protocol& protocol, int block,
                                            const std::string& condition) {
  if (block < 1 || block > static_cast<int>(protocol.blocks.size())) return nullptr;
  for (const protocols::Condition& c :
       protocol.blocks[static_cast<std::size_t>(block - 1)].conditions) {
    if (c.name == condition) return &c.spec;
  }
  return nullptr;
}

}  // namespace balance::lab
