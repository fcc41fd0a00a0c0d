#include "ui/draw_list.h"

namespace balance::ui {

const Shape* DrawList::find(std::string_view tag) const {
  for (const Shape& s : shapes_) {
    if (s.tag == tag) return &s;
  }
  return nullptr;
}

std::vector<const Shape*> DrawList::findAll(std::string_view tag) const {
  std::vector<const Shape*> out;
  for (const Shape& s : shapes_) {
    if (s.tag == tag) out.push_back(&s);
  }
  return out;
}

}  // namespace balance::ui
