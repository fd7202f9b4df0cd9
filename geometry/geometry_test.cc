// Unit tests of the geometry layer against hand-computed answers: region
// algebra, placements, collision, distance, motion planning, swept areas.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/collision.h"
#include "geometry/grid.h"
#include "geometry/motion.h"
#include "geometry/region.h"
#include "geometry/svg.h"

namespace hpn::geometry {
namespace {

Polygon2 box(double x0, double y0, double x1, double y1) {
  return rectangle(Box2{Vec2(x0, y0), Vec2(x1, y1)});
}

TEST(Types, PolygonBasics) {
  Polygon2 cw{{Vec2(0, 0), Vec2(0, 1), Vec2(1, 1), Vec2(1, 0)}};
  EXPECT_DOUBLE_EQ(signed_area(cw), -1);
  EXPECT_DOUBLE_EQ(signed_area(normalised(cw)), 1);
  EXPECT_TRUE(is_convex(cw));
  Polygon2 ell{{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)}};
  EXPECT_FALSE(is_convex(ell));
  auto tris = triangulate(ell);
  double a = 0;
  for (const auto& t : tris) a += signed_area(t);
  EXPECT_EQ(tris.size(), 4u);
  EXPECT_NEAR(a, 3, 1e-12);
  Pose2 p{1, 2, M_PI / 2};
  Pose2 q = compose(p, Pose2{1, 0, 0});
  EXPECT_NEAR(q.x, 1, 1e-12);
  EXPECT_NEAR(q.y, 3, 1e-12);
  Pose2 back = relative(p, q);
  EXPECT_NEAR(back.x, 1, 1e-12);
  EXPECT_NEAR(back.y, 0, 1e-12);
  Path2 path{{Pose2{0, 0, 0}, Pose2{3, 4, 0}, Pose2{3, 4, 1}}};
  EXPECT_DOUBLE_EQ(path_length(path), 6);
  EXPECT_EQ(densify(path, 1, 0.5).poses.size(), 1u + 5 + 2);
}

TEST(Types, ConvexSeparation) {
  Polygon2 a = box(0, 0, 1, 1);
  EXPECT_NEAR(convex_separation(a, box(2, 0, 3, 1)), 1, 1e-12);             // apart by 1 along x
  EXPECT_NEAR(convex_separation(a, box(1, 0.5, 2, 2)), 0, 1e-12);           // touching along an edge
  EXPECT_NEAR(convex_separation(a, box(0.5, 0.25, 2, 0.75)), -0.5, 1e-12);  // overlapping
  Polygon2 tri{{Vec2(2, 2), Vec2(3, 2), Vec2(2, 3)}};
  EXPECT_NEAR(convex_separation(a, tri), 1, 1e-12);  // the best axis is an edge normal of the square
}

TEST(Types, RoundedInflationKeepsOffCornersByTheMargin) {
  // A square 1.2 margins from a corner along its diagonal: the mitred
  // offset (1.41 margins out there) meets it, the rounded one does not;
  // along an edge both move out by the margin.
  const double m = 0.01, d = 1.2 * m / std::sqrt(2.0);
  Polygon2 a = box(0, 0, 1, 1);
  Polygon2 beyond_corner = box(1 + d, 1 + d, 2, 2);
  EXPECT_LT(convex_separation(inflate_convex(a, m), beyond_corner), 0);
  Polygon2 r = inflate_rounded(a, m);
  EXPECT_GT(convex_separation(r, beyond_corner), 0);
  EXPECT_NEAR(convex_separation(r, box(1 + m, 0.2, 2, 0.8)), 0, 1e-12);
  for (const Vec2& v : r.pts) {
    // Every vertex lies on the true offset: the margin from the square.
    const Vec2 nearest(std::clamp(v.x(), 0.0, 1.0), std::clamp(v.y(), 0.0, 1.0));
    EXPECT_NEAR((v - nearest).norm(), m, 1e-12);
  }
  EXPECT_EQ(r.pts.size(), 12u);
}

TEST(Region, BooleansAndContainment) {
  Region a = Region::from_polygon(box(0, 0, 2, 2));
  Region b = Region::from_polygon(box(1, 1, 3, 3));
  Region touching = Region::from_polygon(box(2, 0, 3, 2));
  EXPECT_NEAR(a.unite(b).area(), 7, 1e-12);
  EXPECT_NEAR(a.subtract(b).area(), 3, 1e-12);
  EXPECT_NEAR(a.intersect(b).area(), 1, 1e-12);
  EXPECT_TRUE(a.overlaps(b));
  EXPECT_FALSE(a.overlaps(touching));                              // a shared edge is no overlap
  EXPECT_TRUE(a.contains(Region::from_polygon(box(0, 0, 1, 1))));  // boundary included
  EXPECT_FALSE(a.contains(b));
  EXPECT_TRUE(a.contains_point(Vec2(2, 1)));
  EXPECT_FALSE(a.contains_point(Vec2(2.01, 1)));
  Region ring = Region::from_polygon(box(0, 0, 4, 4)).subtract(Region::from_polygon(box(1, 1, 3, 3)));
  ASSERT_EQ(ring.components().size(), 1u);
  EXPECT_EQ(ring.components()[0].holes.size(), 1u);
  double t = 0;
  for (const auto& tri : ring.triangles()) t += signed_area(tri);
  EXPECT_NEAR(t, 12, 1e-9);
  EXPECT_TRUE(Region().triangles().empty());  // no obstacles: nothing to triangulate
}

TEST(Region, MinkowskiAndPlacements) {
  Region a = Region::from_polygon(box(0, 0, 2, 2));
  EXPECT_NEAR(a.minkowski(box(-0.5, -0.5, 0.5, 0.5)).area(), 9, 1e-9);
  // A 1x1 square fits in a 4x2 room with its centre in [0.5, 3.5] x [0.5, 1.5].
  Region room = Region::from_polygon(box(0, 0, 4, 2));
  Region free = placements(room, Region(), box(-0.5, -0.5, 0.5, 0.5));
  EXPECT_NEAR(free.area(), 3, 1e-9);
  // A pillar at [1.5, 2.5] x [0, 2] leaves two strips, each 0 wide... choose a narrower pillar.
  Region tall = Region::from_polygon(box(0, 0, 4, 3));
  Region pillar = Region::from_polygon(box(1.9, 0, 2.1, 1));
  Region free2 = placements(tall, pillar, box(-0.5, -0.5, 0.5, 0.5));
  EXPECT_FALSE(free2.contains_point(Vec2(2, 0.5)));
  EXPECT_FALSE(free2.contains_point(Vec2(2, 1.4)));
  EXPECT_TRUE(free2.contains_point(Vec2(2, 1.6)));
  EXPECT_TRUE(free2.contains_point(Vec2(0.5, 0.5)));  // in the corner, touching two walls
}

TEST(Region, MinkowskiFallbackAgreesWithCgal) {
  // A square ring and an L-shaped region, grown by a box and by a triangle.
  Region ring = Region::from_polygon(box(0, 0, 4, 4)).subtract(Region::from_polygon(box(1.5, 1.5, 2.5, 2.5)));
  Region ell = Region::from_polygon(
      Polygon2{{Vec2(0, 0), Vec2(3, 0), Vec2(3, 1), Vec2(1, 1), Vec2(1, 3), Vec2(0, 3)}});
  for (const Region* r : {&ring, &ell}) {
    for (const Polygon2& s :
         {box(-0.2, -0.2, 0.2, 0.2), Polygon2{{Vec2(0, 0), Vec2(0.3, 0), Vec2(0, 0.3)}}}) {
      Region exact = r->minkowski(s);
      Region fallback = r->minkowski_by_decomposition(s);
      EXPECT_NEAR(exact.area(), fallback.area(), 1e-9);
      EXPECT_NEAR(exact.subtract(fallback).area(), 0, 1e-9);
      EXPECT_NEAR(fallback.subtract(exact).area(), 0, 1e-9);
      // The unmerged pieces cover the sum exactly.
      Region pieces = Region::from_polygons(r->minkowski_pieces(s));
      EXPECT_NEAR(exact.subtract(pieces).area(), 0, 1e-9);
      EXPECT_NEAR(pieces.subtract(exact).area(), 0, 1e-9);
    }
  }
}

// The scanline grid against the per-point test it replaces, on an L-shape
// with a hole; and with an excluded region, against CGAL's difference.
TEST(Grid, AgreesWithPointTests) {
  Polygon2 ell{{Vec2(0, 0), Vec2(3, 0), Vec2(3, 1), Vec2(1.03, 1), Vec2(1.03, 2.5), Vec2(0, 2.5)}};
  std::vector<Polygon2> holes{box(0.41, 0.33, 0.77, 0.71)};
  const double s = 0.1, slack = 0.06;
  std::vector<RingsView> parts{{&ell, &holes}};
  auto hits = grid_inside(parts, {}, -0.2, -0.2, 3.2, 2.7, s, slack, 100000);
  size_t n = 0;
  for (int j = 0; j <= 29; ++j) {
    for (int i = 0; i <= 34; ++i) {
      Vec2 q(-0.2 + i * s, -0.2 + j * s);
      double c = clearance_inside(ell, holes, q);
      if (c < 0) continue;
      ASSERT_LT(n, hits.size());
      EXPECT_EQ(hits[n].p, q);
      EXPECT_EQ(hits[n].snug, c < slack) << q.transpose();
      ++n;
    }
  }
  EXPECT_EQ(n, hits.size());
  EXPECT_GT(n, 100u);

  Region a = Region::from_polygon(ell).subtract(Region::from_polygon(holes[0]));
  Region cut = Region::from_polygon(box(1.52, -1, 2.23, 0.64));
  Region diff = a.subtract(cut);
  std::vector<RingsView> excluded;
  for (const auto& c : cut.components()) excluded.push_back({&c.outer, &c.holes});
  auto with_cut = grid_inside(parts, excluded, -0.2, -0.2, 3.2, 2.7, s, slack, 100000);
  std::vector<GridHit> want;
  for (int j = 0; j <= 29; ++j) {
    for (int i = 0; i <= 34; ++i) {
      Vec2 q(-0.2 + i * s, -0.2 + j * s);
      for (const auto& c : diff.components()) {
        double d = clearance_inside(c.outer, c.holes, q);
        if (d >= 0) {
          want.push_back({q, d < slack});
          break;
        }
      }
    }
  }
  ASSERT_EQ(with_cut.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(with_cut[i].p, want[i].p);
    EXPECT_EQ(with_cut[i].snug, want[i].snug) << want[i].p.transpose();
  }
  EXPECT_LT(with_cut.size(), hits.size());
  // The row limit: stops after the row that passes it.
  EXPECT_LT(grid_inside(parts, {}, -0.2, -0.2, 3.2, 2.7, s, slack, 10).size(), 40u);

  // The same cut given as overlapping pieces (as the suggesters pass the
  // regions to avoid): the same points, whether a piece meets a row or not.
  std::vector<Polygon2> pieces{box(1.52, -1, 2.0, 0.64), box(1.9, -1, 2.23, 0.3), box(1.9, 0.2, 2.23, 0.64),
                               box(5, 5, 6, 6)};
  std::vector<Polygon2> none;
  std::vector<RingsView> piece_views;
  piece_views.reserve(pieces.size());
  for (const auto& p : pieces) piece_views.push_back({&p, &none});
  auto with_pieces = grid_inside(parts, piece_views, -0.2, -0.2, 3.2, 2.7, s, slack, 100000);
  ASSERT_EQ(with_pieces.size(), with_cut.size());
  for (size_t i = 0; i < with_cut.size(); ++i) EXPECT_EQ(with_pieces[i].p, with_cut[i].p);
}

TEST(Collision, OverlapTouchAndDistance) {
  CollisionScene scene;
  scene.add(7, box(2, 0, 3, 1));
  Footprint unit({box(-0.5, -0.5, 0.5, 0.5)});
  EXPECT_TRUE(scene.collides(unit, Pose2{2.2, 0.5, 0}));
  EXPECT_FALSE(scene.collides(unit, Pose2{1.5, 0.5, 0}));  // touching
  EXPECT_FALSE(scene.collides(unit, Pose2{0.5, 0.5, 0}));
  EXPECT_FALSE(scene.collides(unit, Pose2{2.2, 0.5, 0}, {7}));
  EXPECT_EQ(scene.first_collision(unit, Pose2{2.5, 0.5, 0.3}), 7);
  EXPECT_NEAR(scene.distance(unit, Pose2{0, 0.5, 0}), 1.5, 1e-6);
  // A small body deep inside a big one collides (the pieces are solid).
  CollisionScene big;
  big.add(1, box(0, 0, 10, 10));
  EXPECT_TRUE(big.collides(Footprint({box(-0.1, -0.1, 0.1, 0.1)}), Pose2{5, 5, 0}));
  // Non-convex obstacles are triangulated.
  CollisionScene ell;
  ell.add(2, Polygon2{{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)}});
  Footprint dot({box(-0.05, -0.05, 0.05, 0.05)});
  EXPECT_FALSE(ell.collides(dot, Pose2{1.5, 1.5, 0}));
  EXPECT_TRUE(ell.collides(dot, Pose2{0.5, 1.5, 0}));
}

TEST(Motion, PlansAroundAWallAndStaysClear) {
  seed_motion_planning(1);
  CollisionScene scene;
  scene.add(1, box(2, 0, 2.2, 3));  // a wall with a gap above y = 3
  MotionRequest r;
  r.bounds = Box2{Vec2(0.3, 0.3), Vec2(4.7, 3.7)};
  r.avoid = {{&scene, {}}};
  r.footprint = Footprint({box(-0.3, -0.3, 0.3, 0.3)});
  r.from = Pose2{1, 1, 0};
  r.to = Pose2{3.5, 1, 0};
  auto path = plan_motion(r);
  ASSERT_TRUE(path.has_value());
  EXPECT_GT(path_length(*path), 5.0);  // it goes round the wall, over y = 3
  EXPECT_TRUE(path_clear(scene, r.footprint, *path, {}, 0.002, 0.005));
  r.to = Pose2{2.1, 1.1, 0};  // inside the wall
  EXPECT_FALSE(plan_motion(r).has_value());
}

// Through a narrow doorway (3 cm to spare), from 20 seeds: a path OMPL
// accepts at its own resolution but the 1 cm check rejects (with seed 88,
// shortcut round a door's corner) is searched again, not answered "no
// path" (measured: 19 of 20 before; seeds 1-200, 192 before, 193 now, the
// other 7 spend the whole budget).
TEST(Motion, ThroughADoorwayFromEverySeed) {
  CollisionScene scene;
  scene.add(1, box(1.95, 0.0, 2.05, 0.364));
  scene.add(2, box(1.0, 1.2, 1.1, 3.0));
  scene.add(2, box(2.6, 0.0, 2.7, 1.0));
  scene.add(1, box(1.95, 0.6, 2.05, 0.909));
  scene.add(1, box(1.95, 1.16, 2.05, 3.0));
  MotionRequest r;
  r.bounds = Box2{Vec2(0, 0), Vec2(4, 3)};
  r.avoid = {{&scene, {}}};
  r.footprint = Footprint({box(-0.11, -0.11, 0.11, 0.11)});
  r.from = Pose2{0.25, 0.25, 0};
  r.to = Pose2{2.807, 1.256, 0};
  r.time_limit = 2.0;
  int found = 0;
  for (uint32_t seed = 81; seed <= 100; ++seed) {
    seed_motion_planning(seed);
    auto path = plan_motion(r);
    if (!path) continue;
    ++found;
    EXPECT_TRUE(path_clear(scene, r.footprint, *path, {}, 0.01, 0.02)) << "seed " << seed;
  }
  EXPECT_EQ(found, 20);
  seed_motion_planning(1);
}

TEST(Svg, WellFormed) {
  Svg svg(Box2{Vec2(0, 0), Vec2(2, 2)});
  svg.polygon(box(0, 0, 1, 1), Style{});
  svg.label(Vec2(1, 1), "a <b> & \"c\"");
  std::string s = svg.str();
  EXPECT_NE(s.find("a &lt;b&gt; &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_EQ(s.rfind("</svg>\n"), s.size() - 7);
}

}  // namespace
}  // namespace hpn::geometry
