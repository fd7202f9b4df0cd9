// Plain 2-D geometry shared by the geometric world: points and SE(2) poses
// (Eigen), simple polygons, boxes and paths, with the small algorithms that
// need no library: area, orientation, convexity, ear-clipping triangulation,
// transforms, path interpolation and length. No CGAL, FCL or OMPL here.
#pragma once
#include <Eigen/Geometry>
#include <vector>

namespace hpn::geometry {

using Vec2 = Eigen::Vector2d;

struct Pose2 {
  double x = 0, y = 0, theta = 0;
  Eigen::Isometry2d transform() const;
  Vec2 position() const { return Vec2(x, y); }
};

// The pose of `local` (given in the frame of `frame`) in world coordinates.
Pose2 compose(const Pose2& frame, const Pose2& local);
// The pose of `world` in the frame of `frame`.
Pose2 relative(const Pose2& frame, const Pose2& world);
double wrap_angle(double a);

struct Box2 {
  Vec2 lo{0, 0}, hi{0, 0};
  bool empty() const { return !(hi.x() > lo.x() && hi.y() > lo.y()); }
  void extend(const Vec2& p);
  Vec2 size() const { return hi - lo; }
};

// A simple polygon, counter-clockwise after normalise().
struct Polygon2 {
  std::vector<Vec2> pts;
};

double signed_area(const Polygon2& p);
Polygon2 normalised(Polygon2 p);  // counter-clockwise
bool is_convex(const Polygon2& p);
Polygon2 transformed(const Polygon2& p, const Pose2& pose);
Polygon2 reflected(const Polygon2& p);  // through the origin: -p
Box2 bounds(const Polygon2& p);
Vec2 centroid(const Polygon2& p);
Polygon2 rectangle(const Box2& b);
// Triangles covering a simple polygon (ear clipping), counter-clockwise each.
std::vector<Polygon2> triangulate(const Polygon2& p);
// The convex polygon grown outwards by `margin` (each edge moved out).
Polygon2 inflate_convex(const Polygon2& p, double margin);
// The same with each corner cut round by two chords of the arc of radius
// `margin` about it (at a right angle, within 0.08 margin of the true
// offset), where inflate_convex reaches 1.4 margin out from a right angle:
// shapes `margin` apart across a corner then do not meet.
Polygon2 inflate_rounded(const Polygon2& p, double margin);
// The convex hull of a set of points (counter-clockwise).
Polygon2 convex_hull(std::vector<Vec2> pts);
// Convex pieces: the polygon itself when convex, else its triangles.
std::vector<Polygon2> convex_pieces(const Polygon2& p);
// Separation of two convex counter-clockwise polygons along the best of
// their edge normals: positive, they lie at least that far apart; negative,
// their interiors overlap (by at least its size along every such axis).
double convex_separation(const Polygon2& a, const Polygon2& b);

// Distance from q to the segment from a to b.
double segment_distance(const Vec2& q, const Vec2& a, const Vec2& b);

// How far q lies inside the polygon with holes: its distance to the nearest
// edge when it is strictly inside (more than 1e-9 m from every edge), else -1.
double clearance_inside(const Polygon2& outer, const std::vector<Polygon2>& holes, const Vec2& q);

struct Path2 {
  std::vector<Pose2> poses;
};

// Translation in metres plus rotation in radians, along the path.
double path_length(const Path2& p);
// Interpolates so consecutive poses differ by at most `step` metres and `turn` radians.
Path2 densify(const Path2& p, double step, double turn);

}  // namespace hpn::geometry
