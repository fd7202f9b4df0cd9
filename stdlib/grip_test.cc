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
  for (const auto& body : t.w->scene().bodies) side = side || std::hypot(body.grip.x, body.grip.y) > 0.1;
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

TEST(Grip, ABodyTuckedIntoTheFarCornerIsReachedAtAnAngle) {
  // Over the box, or straight beside it, the robot leaves the workspace;
  // at 45 degrees it fits, but the box it holds would, at home, stick out
  // through the south wall. Halfway between (about 26 degrees) both fit.
  TestWorld t(R"(workspace rect(0, 0, 3, 3)
  robot box(0.2, 0.2) at (0.25, 0.25)
  body a box(0.14, 0.14) at (2.915, 0.085))",
              "a");
  ASSERT_TRUE(t.w);
  planner::ValueId p = 0;
  path_to(t, "a", &p);
  ASSERT_NE(p, 0u);
  planner::ValueId loc = t.call("location", {t.obj("a"), t.start()});
  auto picked = t.w->execute(t.primitive("pick", {t.obj("a"), loc, p}));
  ASSERT_TRUE(picked.ok) << picked.reason;
  const Body& a = t.w->scene().bodies[0];
  double heading = std::atan2(a.grip.y, a.grip.x);  // from the body to where the robot stands
  EXPECT_GT(std::fabs(std::remainder(heading, M_PI / 4)), 0.1) << heading;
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

// The untangling of grips (untangle_grips): where the grips chosen one body
// at a time leave two bodies each in the other's way, another grip of one of
// them breaks the cycle; a cycle no single grip undoes is left and counted.
TEST(Grip, UntanglingBreaksACycleOfBodiesInEachOthersWay) {
  std::vector<std::vector<GripOption>> options(3);
  options[0] = {{Pose2{}, {1}}, {Pose2{}, {2}}};  // a: touching b, else c
  options[1] = {{Pose2{}, {0}}};                  // b: only touching a
  options[2] = {{Pose2{}, {}}};
  std::vector<size_t> choice{0, 0, 0};
  EXPECT_EQ(untangle_grips(options, &choice), 0u);
  EXPECT_EQ(choice, (std::vector<size_t>{1, 0, 0}));
}

TEST(Grip, UntanglingPrefersTheGripTouchingFewest) {
  std::vector<std::vector<GripOption>> options(4);
  options[0] = {{Pose2{}, {1}}, {Pose2{}, {2, 3}}, {Pose2{}, {3}}};
  options[1] = {{Pose2{}, {2}}};
  options[2] = {{Pose2{}, {0}}};  // a -> b -> c -> a
  options[3] = {};                // no option at all
  std::vector<size_t> choice{0, 0, 0, 0};
  EXPECT_EQ(untangle_grips(options, &choice), 0u);
  EXPECT_EQ(choice[0], 2u);
}

TEST(Grip, UntanglingLeavesACycleNoSingleGripUndoes) {
  std::vector<std::vector<GripOption>> options(2);
  options[0] = {{Pose2{}, {1}}};
  options[1] = {{Pose2{}, {0}}, {Pose2{}, {0}}};
  std::vector<size_t> choice{0, 0};
  EXPECT_EQ(untangle_grips(options, &choice), 2u);
}

// Cluttered retrieval with 25 obstructions (bench/clutter_gen.py 25 3): the
// target's grip over it touched o20, o20's every grip touches the target,
// so neither could ever be picked; untangled, the target is gripped from a
// side and no two bodies stand each in the other's way where they are grasped.
TEST(Grip, ClutterWhereTheNearestGripsBlockEachOther) {
  std::string objects = "target";
  for (int i = 0; i < 25; ++i) objects += ", o" + std::to_string(i);
  TestWorld t(R"(workspace rect(0, 0, 2.5, 2.5)
  robot box(0.2, 0.2) at (0.25, 0.25)
  body target box(0.14, 0.14) at (1.25, 1.25)
  body o0 box(0.105, 0.141) at (1.274, 1.563, 1.966)
  body o1 box(0.175, 0.121) at (1.532, 1.242, 2.008)
  body o2 box(0.121, 0.158) at (1.741, 1.347, 2.761)
  body o3 box(0.109, 0.170) at (1.124, 0.701, 1.397)
  body o4 box(0.065, 0.070) at (1.722, 1.048, 0.682)
  body o5 box(0.138, 0.138) at (1.075, 1.403, 2.841)
  body o6 box(0.195, 0.186) at (1.508, 1.674, 1.788)
  body o7 box(0.126, 0.200) at (1.765, 0.772, 0.973)
  body o8 box(0.055, 0.080) at (1.550, 1.407, 1.282)
  body o9 box(0.056, 0.180) at (1.138, 1.157, 0.986)
  body o10 box(0.134, 0.143) at (1.042, 0.986, 2.955)
  body o11 box(0.158, 0.086) at (0.985, 1.238, 0.946)
  body o12 box(0.086, 0.078) at (1.327, 1.695, 1.367)
  body o13 box(0.075, 0.101) at (0.795, 1.436, 2.043)
  body o14 box(0.084, 0.068) at (1.455, 1.069, 1.664)
  body o15 box(0.171, 0.102) at (1.376, 0.915, 0.407)
  body o16 box(0.091, 0.102) at (1.134, 1.679, 1.310)
  body o17 box(0.150, 0.160) at (1.587, 0.962, 1.771)
  body o18 box(0.137, 0.170) at (1.568, 0.721, 0.114)
  body o19 box(0.051, 0.100) at (0.922, 1.069, 1.370)
  body o20 box(0.158, 0.140) at (1.392, 1.424, 1.743)
  body o21 box(0.064, 0.121) at (1.422, 1.212, 0.518)
  body o22 box(0.063, 0.094) at (0.776, 0.873, 2.670)
  body o23 box(0.067, 0.054) at (1.661, 1.473, 3.036)
  body o24 box(0.081, 0.131) at (0.869, 0.993, 1.458))",
              objects);
  ASSERT_TRUE(t.w);
  const auto& bodies = t.w->scene().bodies;
  // With eight sides only, the robot over the target touched o20 and every
  // grip of o20 touched the target: untangling moved the target's grip
  // beside it. Every side of o20 meets a body, so the halfway sides are
  // tried too, and one of them is clear of the target. Either way no two
  // bodies stand each in the other's way.
  for (size_t i = 0; i < bodies.size(); ++i) {
    for (size_t j = i + 1; j < bodies.size(); ++j) {
      auto stands_on = [&](size_t a, size_t b) {
        Pose2 at = geometry::compose(bodies[a].pose, bodies[a].grip);
        Polygon2 robot = geometry::transformed(geometry::rectangle({Vec2(-0.1, -0.1), Vec2(0.1, 0.1)}), at);
        return convex_overlap(robot, geometry::transformed(bodies[b].shape, bodies[b].pose));
      };
      EXPECT_FALSE(stands_on(i, j) && stands_on(j, i)) << i << " and " << j;
    }
  }
}
}  // namespace
}  // namespace hpn::stdlib
