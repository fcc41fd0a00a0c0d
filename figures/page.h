#pragma once
// Figures stacked on one page, top to bottom, all of the page's width (a trial's state,
// input and mv over one time axis), written as one PNG, SVG or PDF like a single Figure.

#include <string>
#include <vector>

#include "figures/figure.h"

namespace balance::figures {

class Page {
 public:
  explicit Page(int width) : width_(width) {}
  // A figure of the page's width below the others (its height is its own).
  void add(Figure f);
  int width() const { return width_; }
  int height() const;
  const std::vector<Figure>& figures() const { return figures_; }

  // Each figure drawn in its own band; layouts (if given) get one Layout per figure, in page
  // pixels.
  void draw(cairo_t* cr, std::vector<Layout>* layouts = nullptr) const;
  image::Image render() const;
  // As Figure::save: .png, .svg or .pdf by the extension.
  void save(const std::string& path) const;

 private:
  int width_;
  std::vector<Figure> figures_;
};

}  // namespace balance::figures
