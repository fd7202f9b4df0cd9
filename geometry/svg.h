// A small SVG writer for drawings of the world: polygons, regions with
// holes, paths and labels in world coordinates (y up), escaped text, one
// well-formed document.
#pragma once
#include <string>
#include <vector>

#include "geometry/region.h"
#include "geometry/types.h"

namespace hpn::geometry {

struct Style {
  std::string fill = "none";
  std::string stroke = "black";
  double stroke_width = 0.02;  // metres
  double opacity = 1.0;
  bool dashed = false;
};

class Svg {
 public:
  explicit Svg(const Box2& view, double pixels_per_metre = 80);
  void polygon(const Polygon2& p, const Style& s);
  void region(const Region& r, const Style& s);
  void path(const Path2& p, const Style& s);
  void circle(const Vec2& centre, double radius, const Style& s);
  void label(const Vec2& at, const std::string& text, double size = 0.25, const std::string& color = "black");
  void title(const std::string& text);
  std::string str() const;

 private:
  std::string xy(const Vec2& p) const;
  Box2 view_;
  double scale_;
  std::string title_;
  std::vector<std::string> items_;
};

std::string xml_escape(const std::string& s);

}  // namespace hpn::geometry
