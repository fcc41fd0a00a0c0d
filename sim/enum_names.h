#pragma once
// An enum's value names as one table in the enum's order (values 0, 1, ...): the text the
// CLI, the database and protocol files use, instead of a switch per enum.

#include <cstddef>
#include <string_view>

namespace balance::sim {

template <typename E, std::size_t N>
constexpr std::string_view enumName(E e, const std::string_view (&names)[N]) {
  const auto i = static_cast<std::size_t>(e);
  return i < N ? names[i] : std::string_view("?");
}

}  // namespace balance::sim
