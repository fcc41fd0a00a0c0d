#include "sim/analysis/method.h"

#include <iterator>
#include <string_view>

#include "sim/enum_names.h"

namespace balance::sim {

namespace {
// In the enums' order.
constexpr std::string_view kMethodNames[] = {"",
                                             "any spectrum",
                                             "Gauss-Lucas",
                                             "Gauss-Lucas (multipliers)",
                                             "Hurwitz sign",
                                             "maximal multiplicity",
                                             "numerical search"};
constexpr std::string_view kVerdictNames[] = {"critical delay",
                                              "stabilizable at every scanned delay",
                                              "not stabilizable at any scanned delay"};
static_assert(std::size(kMethodNames) == static_cast<std::size_t>(Method::NumericalSearch) + 1);
static_assert(std::size(kVerdictNames) == static_cast<std::size_t>(DelayVerdict::NeverStable) + 1);
}  // namespace

std::string methodName(Method m) {
  return std::string(enumName(m, kMethodNames));
}

std::string verdictName(DelayVerdict v) {
  return std::string(enumName(v, kVerdictNames));
}

}  // namespace balance::sim
