#pragma once
// Draw list -> triangles (still GL-free): what the GL renderer uploads.
//
// World shapes are emitted in metres and screen shapes in pixels; the renderer maps each
// batch with its own transform. All world shapes are drawn first, then all screen shapes
// (text and the latency patch are always on top), each batch in draw-list order. Curves are
// split finely enough that no chord is longer than kMaxChordPx on screen.
//
// Anti-aliasing is geometric: every shape is a convex polygon (or a ring) whose edges get a
// fringe kFringePx wide, centred on the true edge, across which the vertex alpha ramps from
// the shape's alpha to 0; the covered area weighted by alpha equals the shape's area. This
// is as smooth as 4x multisampling at a twentieth of its cost on llvmpipe (ui_bench).

#include <cstdint>
#include <functional>
#include <vector>

#include "ui/draw_list.h"
#include "ui/view.h"

namespace balance::ui {

inline constexpr double kMaxChordPx = 3.0;  // px, longest straight piece of a drawn circle
inline constexpr double kFringePx = 1.0;    // px, width of the anti-aliasing ramp

struct Vertex {
  float x = 0, y = 0;      // m (world batch) or px (screen batch)
  float u = -1, v = -1;    // font atlas coordinates; u < 0 means untextured
  std::uint32_t rgba = 0;  // 8 bits per channel, R in the lowest byte
};

struct Mesh {
  std::vector<Vertex> world;   // triangle list
  std::vector<Vertex> screen;  // triangle list
  void clear() {
    world.clear();
    screen.clear();
  }
};

std::uint32_t packColor(const Color& c);

// Lays out one text item as textured triangles appended to `out` (ui/font_atlas.h).
using TextLayout = std::function<void(const Text&, std::vector<Vertex>& out)>;

// Appends the triangles of every shape of `list`. Text items go through `layout` (skipped
// when it is empty).
void tessellate(const DrawList& list, const View& view, Mesh& out, const TextLayout& layout = {});

// Segments used for a circle of radius r_px pixels.
int circleSegments(double r_px);

}  // namespace balance::ui
