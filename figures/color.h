#pragma once
// Colours of the figures: sRGB components in [0, 1] as cairo takes them, and a sequential
// colour scale for heat maps.

#include <cstdint>
#include <vector>

namespace balance::figures {

struct Color {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;  // sRGB and opacity, each in [0, 1]

  static constexpr Color rgb8(int r8, int g8, int b8) {
    return {r8 / 255.0, g8 / 255.0, b8 / 255.0, 1.0};
  }
  friend bool operator==(const Color&, const Color&) = default;
};

inline constexpr Color kBlack = Color::rgb8(20, 20, 20);
inline constexpr Color kWhite = Color::rgb8(255, 255, 255);
inline constexpr Color kGrey = Color::rgb8(60, 60, 60);

// Piecewise-linear interpolation between colour stops spaced evenly over [0, 1].
class ColorScale {
 public:
  // Five stops of matplotlib's viridis (perceptually uniform, readable in grey and by
  // readers with red-green colour blindness).
  static ColorScale viridis();
  explicit ColorScale(std::vector<Color> stops);  // at least two

  // t is clamped to [0, 1].
  Color at(double t) const;

 private:
  std::vector<Color> stops_;
};

}  // namespace balance::figures
