#pragma once
// Stage one of rendering: a GL-free list of shapes, in drawing order.
//
// World shapes are in metres (x right, y up, the plant's pivot or track at the origin);
// screen shapes (text, the latency-check patch) are in pixels (origin at the top-left
// corner, y down). A View (ui/view.h) maps one to the other. Each shape carries a tag
// naming the body it draws ("ball", "beam", ...) so tests can find it without GL.

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ui/color.h"

namespace balance::ui {

struct Vec2 {
  double x = 0, y = 0;
};

enum class Space { World, Screen };

// A filled convex polygon (points in order, either orientation).
struct Polygon {
  std::vector<Vec2> points;
  Color fill;
};

// A filled disc, or when outline > 0 a ring spanning radius +- outline/2 (same units).
struct Circle {
  Vec2 centre;
  double radius = 0;
  Color fill;
  double outline = 0;
};

// A thick straight segment with square ends, or round caps.
struct Segment {
  Vec2 a, b;
  double width = 0;
  Color color;
  bool round_caps = false;
};

enum class Align { Left, Centre, Right };

// A line of text; always in screen space. anchor is the baseline's reference point (px).
struct Text {
  std::string text;
  Vec2 anchor;
  double size_px = 24;  // nominal font size (px)
  Color color;
  Align align = Align::Centre;
};

struct Shape {
  std::string tag;
  Space space = Space::World;
  std::variant<Polygon, Circle, Segment, Text> geometry;
};

class DrawList {
 public:
  void clear(Color background) {
    background_ = background;
    shapes_.clear();
  }
  void add(std::string tag, Space space, Polygon p) {
    shapes_.push_back({std::move(tag), space, std::move(p)});
  }
  void add(std::string tag, Space space, Circle c) {
    shapes_.push_back({std::move(tag), space, c});
  }
  void add(std::string tag, Space space, Segment s) {
    shapes_.push_back({std::move(tag), space, s});
  }
  void add(std::string tag, Text t) {
    shapes_.push_back({std::move(tag), Space::Screen, std::move(t)});
  }

  Color background() const { return background_; }
  const std::vector<Shape>& shapes() const { return shapes_; }
  // The first shape with this tag, or nullptr.
  const Shape* find(std::string_view tag) const;
  // Every shape with this tag.
  std::vector<const Shape*> findAll(std::string_view tag) const;

 private:
  Color background_;
  std::vector<Shape> shapes_;
};

}  // namespace balance::ui
