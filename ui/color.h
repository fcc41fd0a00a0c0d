#pragma once
// Colours of the scenes: straight (not premultiplied) RGBA, each channel in [0, 1].

namespace balance::ui {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

// The scene palette: high contrast on a dark background, distinct hues per body so tests
// (and subjects) can tell the parts apart.
namespace palette {
inline constexpr Color kBackground{0.08f, 0.09f, 0.11f, 1.0f};
inline constexpr Color kGround{0.30f, 0.32f, 0.36f, 1.0f};
inline constexpr Color kBeam{0.85f, 0.62f, 0.20f, 1.0f};   // see-saw
inline constexpr Color kPivot{0.55f, 0.58f, 0.64f, 1.0f};  // pivots, supports
inline constexpr Color kBall{0.20f, 0.60f, 0.95f, 1.0f};
inline constexpr Color kCart{0.30f, 0.78f, 0.45f, 1.0f};  // carts and the stick's base
inline constexpr Color kRod{0.93f, 0.93f, 0.95f, 1.0f};   // pendulum, stick, body
inline constexpr Color kWheel{0.85f, 0.30f, 0.35f, 1.0f};
inline constexpr Color kMarker{0.25f, 0.90f, 0.90f, 1.0f};   // the wheel's rim marker
inline constexpr Color kTarget{0.95f, 0.90f, 0.25f, 0.35f};  // target zone (translucent)
inline constexpr Color kText{0.95f, 0.95f, 0.95f, 1.0f};
inline constexpr Color kFlashOn{1.0f, 1.0f, 1.0f, 1.0f};  // latency-check patch
inline constexpr Color kFlashOff{0.0f, 0.0f, 0.0f, 1.0f};
}  // namespace palette

}  // namespace balance::ui
