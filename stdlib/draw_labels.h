// Where the drawing's labels go (draw.cc). A region's inside it, clear of
// bodies and obstacles, placed first. A body's: inside a body large enough
// to hold its name, else beside it, clear of every other body, every
// obstacle and every label placed before, with a leader line back to the
// body; where clutter leaves no such place, the body gets a number and its
// name goes in a legend below the drawing. Sizes are in metres; a label's
// box is estimated from its length and font size.
#pragma once
#include <string>
#include <vector>

#include "geometry/region.h"
#include "geometry/types.h"

namespace hpn::stdlib {

struct PlacedLabel {
  enum class Where { kInside, kBeside, kLegend } where = Where::kInside;
  geometry::Vec2 at;      // the text's centre (kLegend: the number's, at the body)
  geometry::Vec2 leader;  // kBeside: where the leader line meets the body
  int number = 0;         // kLegend: the body's number in the legend, from 1
};

class LabelPlacer {
 public:
  // `bodies`: every body's polygon as drawn; labels stay inside `area`.
  LabelPlacer(const geometry::Box2& area, const geometry::Region& obstacles,
              std::vector<geometry::Polygon2> bodies, double font);
  // The label of body i (its text `text`), placed after those before it.
  PlacedLabel place(size_t i, const std::string& text);
  // A region's label, in `font`, inside the region and clear of the bodies,
  // the obstacles and the labels placed before: along its top edge first
  // (the centre, then out to either side), then row by row lower down;
  // where nothing is clear, at the top edge's centre. The text's centre.
  geometry::Vec2 place_region(const geometry::Polygon2& area, const std::string& text, double font);
  // The box a text of `chars` characters takes centred at `c`.
  geometry::Box2 text_box(const geometry::Vec2& c, size_t chars) const;

 private:
  bool clear(const geometry::Box2& b, size_t own) const;  // of others' bodies, obstacles, labels; in the area
  bool inside(const geometry::Box2& b, size_t own) const;

  geometry::Box2 area_;
  std::vector<std::pair<geometry::Polygon2, geometry::Box2>> obstacles_;  // triangles with their boxes
  std::vector<geometry::Polygon2> bodies_;
  std::vector<std::vector<std::pair<geometry::Polygon2, geometry::Box2>>> pieces_;  // by body
  std::vector<geometry::Box2> placed_;
  double font_;
  int legend_ = 0;
};

}  // namespace hpn::stdlib
