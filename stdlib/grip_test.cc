// How the robot grips bodies in clutter (geo_grip.cc, suggest_paths): two
// bodies standing close are both grasped, and in random clutter after
// PRBench's ClutteredRetrieval2D no two bodies stand each in the other's
// way (each one's path to it crossing the other), so some order of moving
// them exists.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "stdlib/geo_world.h"
#include "stdlib/testing.h"

namespace hpn::stdlib {
namespace {

using geometry::Polygon2;
using geometry::Pose2;
using geometry::Vec2;

// The swept volume of the path to o where it stands.
planner::ValueId path_to(TestWorld& t, const std::string& o, planner::ValueId* path) {
  planner::ValueId home = t.w->home();
  planner::ValueId loc = t.call("location", {t.obj(o), t.start()});
  auto paths = t.seq(t.call("suggest_paths", {t.obj(o), loc, home, t.start()}));
  EXPECT_EQ(paths.size(), 1u) << o;
  if (paths.empty()) return planner::kNoValue;
  if (path) *path = paths[0];
  return t.call("swept_vol", {paths[0]});
}

TEST(Grip, NeighboursTooCloseToStandOverAreGraspedFromTheSide) {
  // The robot (0.2 m) over either box would stand on the other.
  TestWorld t(R"(workspace rect(0, 0, 3, 3)
  robot box(0.2, 0.2) at (0.3, 0.3)
  body a box(0.1, 0.1) at (1.5, 1.5)
  body b box(0.1, 0.1) at (1.62, 1.5))",
              "a, b");
  ASSERT_TRUE(t.w);
  bool side = false;
  for (const auto& body : t.w->bodies()) side = side || std::hypot(body.grip.x, body.grip.y) > 0.1;
  EXPECT_TRUE(side);
  planner::ValueId pa = 0, pb = 0;
  planner::ValueId to_a = path_to(t, "a", &pa), to_b = path_to(t, "b", &pb);
  bool a_blocked = t.test("overlaps", {t.obj("b"), to_a});
  bool b_blocked = t.test("overlaps", {t.obj("a"), to_b});
  EXPECT_FALSE(a_blocked && b_blocked);
  // Whichever is free first is picked and put back where it was.
  std::string first = a_blocked ? "b" : "a";
  planner::ValueId p = a_blocked ? pb : pa;
  planner::ValueId loc = t.call("location", {t.obj(first), t.start()});
  auto picked = t.w->execute(t.primitive("pick", {t.obj(first), loc, p}));
  ASSERT_TRUE(picked.ok) << picked.reason;
  auto placed = t.w->execute(t.primitive("place", {t.obj(first), loc, p}));
  ASSERT_TRUE(placed.ok) << placed.reason;
}

// Do two convex polygons overlap? (separating axes)
bool convex_overlap(const Polygon2& a, const Polygon2& b) {
  for (const Polygon2* p : {&a, &b}) {
    for (size_t i = 0; i < p->pts.size(); ++i) {
      Vec2 e = p->pts[(i + 1) % p->pts.size()] - p->pts[i];
      Vec2 n(e.y(), -e.x());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const Vec2& v : a.pts) amin = std::min(amin, v.dot(n)), amax = std::max(amax, v.dot(n));
      for (const Vec2& v : b.pts) bmin = std::min(bmin, v.dot(n)), bmax = std::max(bmax, v.dot(n));
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

// Boxes of 0.05-0.2 m around a 0.14 m target in a 2.5 m room, none
// overlapping (1 cm apart), with the robot's corner kept free.
std::string clutter(std::mt19937& rng, int n, std::string* objects) {
  struct Box {
    double x, y, w, h, th;
  };
  std::vector<Box> boxes{{1.25, 1.25, 0.14, 0.14, 0}};
  auto poly = [](const Box& b) {
    return geometry::transformed(geometry::rectangle({Vec2(-b.w / 2, -b.h / 2), Vec2(b.w / 2, b.h / 2)}),
                                 Pose2{b.x, b.y, b.th});
  };
  std::normal_distribution<double> around(1.25, 0.25);
  std::uniform_real_distribution<double> side(0.05, 0.2), turn(0, M_PI);
  for (int tries = 0; static_cast<int>(boxes.size()) <= n && tries < 100000; ++tries) {
    Box b{around(rng), around(rng), side(rng), side(rng), turn(rng)};
    if (b.x < 0.6 && b.y < 0.6) continue;
    auto p = geometry::inflate_convex(poly(b), 0.005);
    bool ok = true;
    for (const Vec2& v : p.pts) ok = ok && v.x() > 0.02 && v.x() < 2.48 && v.y() > 0.02 && v.y() < 2.48;
    for (const Box& o : boxes) ok = ok && !convex_overlap(p, geometry::inflate_convex(poly(o), 0.005));
    if (ok) boxes.push_back(b);
  }
  std::ostringstream s;
  s << "workspace rect(0, 0, 2.5, 2.5)\n  robot box(0.2, 0.2) at (0.25, 0.25)\n";
  for (size_t i = 0; i < boxes.size(); ++i) {
    std::string name = i == 0 ? "target" : "o" + std::to_string(i);
    *objects += (i ? ", " : "") + name;
    s << "  body " << name << " box(" << boxes[i].w << ", " << boxes[i].h << ") at (" << boxes[i].x << ", "
      << boxes[i].y << ", " << boxes[i].th << ")\n";
  }
  return s.str();
}

TEST(Grip, NoTwoBodiesInClutterBlockEachOther) {
  std::mt19937 rng(7);
  for (int world = 0; world < 3; ++world) {
    std::string objects;
    std::string block = clutter(rng, 10, &objects);
    TestWorld t(block, objects);
    ASSERT_TRUE(t.w) << block;
    std::vector<std::string> names;
    std::stringstream in(objects);
    for (std::string name; std::getline(in, name, ',');)
      names.push_back(name.substr(name.find_first_not_of(' ')));
    std::vector<planner::ValueId> swept;
    swept.reserve(names.size());
    for (const auto& n : names) swept.push_back(path_to(t, n, nullptr));
    for (size_t i = 0; i < names.size(); ++i) {
      for (size_t j = i + 1; j < names.size(); ++j) {
        bool i_blocked = t.test("overlaps", {t.obj(names[j]), swept[i]});
        bool j_blocked = t.test("overlaps", {t.obj(names[i]), swept[j]});
        EXPECT_FALSE(i_blocked && j_blocked) << names[i] << " and " << names[j] << " in\n" << block;
      }
    }
  }
}

}  // namespace
}  // namespace hpn::stdlib
