#include "app/size_option.h"

#include <string>

#include "app/cli_util.h"

namespace balance::app {

PixelSize parsePixelSize(std::string_view text, std::string_view arg) {
  const std::size_t x = text.find('x');
  const auto fail = [&] {
    return UsageError(arg, "'" + std::string(text) +
                               "' is not a size WxH in pixels (e.g. 1280x720, "
                               "each 16..8192)");
  };
  if (x == std::string_view::npos) throw fail();
  PixelSize s;
  try {
    s.width = static_cast<int>(parseCount(text.substr(0, x), arg));
    s.height = static_cast<int>(parseCount(text.substr(x + 1), arg));
  } catch (const UsageError&) {
    throw fail();
  }
  if (s.width < 16 || s.height < 16 || s.width > 8192 || s.height > 8192) throw fail();
  return s;
}

}  // namespace balance::app
