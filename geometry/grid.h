// Grid points inside polygons with holes, by scanline: for each row of the
// grid the rings' crossings are found once, so n points over e edges cost
// about n + rows * e, where testing each point against each edge costs n * e.
// The suggesters' placement grids are the caller.
#pragma once
#include <vector>

#include "geometry/types.h"

namespace hpn::geometry {

// One polygon with holes, borrowed.
struct RingsView {
  const Polygon2* outer;
  const std::vector<Polygon2>* holes;
};

struct GridHit {
  Vec2 p;
  bool snug;  // within `slack` of an edge of the polygon it lies in
};

// The points (x0 + i * spacing, y0 + j * spacing) up to (x_hi, y_hi), row by
// row from the bottom, that lie strictly inside one of `parts` (more than
// 1e-9 from its edges) and strictly outside every part of `exclude`: the
// grid inside parts minus exclude, tested without computing the difference.
// A point is snug when it lies within `slack` of an edge of its part or of
// an excluded part (the difference's boundary is made of those edges).
// Stops after the row in which more than `max_points` were found.
std::vector<GridHit> grid_inside(const std::vector<RingsView>& parts, const std::vector<RingsView>& exclude,
                                 double x0, double y0, double x_hi, double y_hi, double spacing, double slack,
                                 size_t max_points);

}  // namespace hpn::geometry
