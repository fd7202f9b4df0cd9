// Tests of the geometric world: every built-in against hand-computed
// geometry, the primitives' refusals, start-state checks, and properties over
// random worlds (parking never overlaps what it must avoid, suggested paths
// stay clear at a finer resolution, placing at a suggested placement works).
#include "stdlib/geo_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

#include "geometry/motion.h"
#include "ir/stdlib_signatures.h"
#include "planner/task.h"
#include "stdlib/testing.h"

namespace hpn::stdlib {
namespace {

using planner::ValueId;
using World = TestWorld;

const std::string kRoom =
    "  workspace rect(0, 0, 10, 6)\n  robot box(0.5, 0.5) at (1, 1)\n"
    "  region left = rect(0, 0, 5, 6)\n  region shelf = rect(8, 4, 9.5, 5.5)\n"
    "  region strip = rect(2.9, 0, 3.1, 6)\n  region dock = rect(6, 0.5, 7.5, 2)\n"
    "  body a box(0.4, 0.4) at (2, 3)\n  body b box(0.4, 0.4) at (3, 3)\n  body c box(0.4, 0.4) at (8.5, "
    "4.5)";

TEST(GeoWorld, Tests) {
  World t(kRoom);
  ASSERT_TRUE(t.w) << (t.issues.empty() ? "" : t.issues[0].message);
  EXPECT_TRUE(t.test("in_region", {t.obj("a"), t.region("left")}));
  EXPECT_FALSE(t.test("in_region", {t.obj("c"), t.region("left")}));
  EXPECT_TRUE(t.test("in_region", {t.obj("c"), t.region("shelf")}));
  EXPECT_TRUE(t.test("overlaps", {t.obj("b"), t.region("strip")}));
  EXPECT_FALSE(t.test("overlaps", {t.obj("a"), t.region("strip")}));
  EXPECT_FALSE(t.test("in_region", {t.obj("b"), t.region("strip")}));  // b is wider than the strip
  ValueId except_b = t.task->values.set({t.obj("b")});
  ValueId none = t.task->values.set({});
  EXPECT_FALSE(t.test("clear_except", {t.region("strip"), none}));
  EXPECT_TRUE(t.test("clear_except", {t.region("strip"), except_b}));
  EXPECT_TRUE(t.test("clear_except", {t.region("shelf"), t.task->values.set({t.obj("c")})}));
}

TEST(GeoWorld, RegionFunctions) {
  World t(kRoom);
  ASSERT_TRUE(t.w);
  EXPECT_EQ(t.call("disjoint", {t.region("left"), t.region("shelf")}), planner::kTrue);
  EXPECT_EQ(t.call("overlaps_region", {t.region("left"), t.region("strip")}), planner::kTrue);
  EXPECT_EQ(t.call("contains", {t.region("left"), t.region("strip")}), planner::kTrue);
  EXPECT_EQ(t.call("contains", {t.region("strip"), t.region("left")}), planner::kFalse);
  ValueId loc = t.call("location", {t.obj("a"), t.start()});
  EXPECT_NEAR(t.w->scene().footprint_region(0).area(), 0.16, 1e-9);
  EXPECT_EQ(t.call("contains", {loc, loc}), planner::kTrue);
  EXPECT_EQ(t.call("location", {t.obj("a"), t.start()}), loc);  // the same footprint, the same value
}

TEST(GeoWorld, MustOverlapIsSureOrSaysNo) {
  World t(kRoom);
  ASSERT_TRUE(t.w);
  ValueId at_a = t.call("location", {t.obj("a"), t.start()});  // (2, 3), inside left
  ValueId at_b = t.call("location", {t.obj("b"), t.start()});  // (3, 3), across the strip
  // A footprint of the body: it meets what it meets.
  EXPECT_EQ(t.call("must_overlap", {t.obj("a"), at_a, t.region("left")}), planner::kTrue);
  EXPECT_EQ(t.call("must_overlap", {t.obj("a"), at_a, t.region("strip")}), planner::kFalse);
  EXPECT_EQ(t.call("must_overlap", {t.obj("b"), at_b, t.region("strip")}), planner::kTrue);
  // Another body's footprint is only a region: b inside a's footprint would
  // lie inside left, but nothing says b fits there clear of the strip.
  EXPECT_EQ(t.call("must_overlap", {t.obj("b"), at_a, t.region("left")}), planner::kTrue);
  EXPECT_EQ(t.call("must_overlap", {t.obj("b"), at_b, t.region("dock")}), planner::kFalse);
  // A region inside another: anywhere in it, the body meets the outer one;
  // a region partly outside proves nothing.
  EXPECT_EQ(t.call("must_overlap", {t.obj("a"), t.region("strip"), t.region("left")}), planner::kTrue);
  EXPECT_EQ(t.call("must_overlap", {t.obj("a"), t.region("left"), t.region("strip")}), planner::kFalse);
}

TEST(GeoWorld, SuggestSourcesAddsRegionPlacementsOnlyForAFlatPlan) {
  World t(kRoom);
  ASSERT_TRUE(t.w);
  ValueId flat_start = t.task->values.state(true);
  ValueId at_a = t.call("location", {t.obj("a"), t.start()});
  // Refining in the now: the body is where it stands.
  EXPECT_EQ(t.seq(t.call("suggest_sources", {t.obj("a"), t.start()})), std::vector<ValueId>{at_a});
  // A flat plan: that first, then where Place would put it in each region.
  std::vector<ValueId> all = t.seq(t.call("suggest_sources", {t.obj("a"), flat_start}));
  ASSERT_GT(all.size(), 1u);
  EXPECT_EQ(all[0], at_a);
  for (const char* r : {"shelf", "dock"}) {
    for (ValueId place : t.seq(t.call("suggest_placements", {t.obj("a"), t.region(r), t.start()}))) {
      EXPECT_NE(std::find(all.begin(), all.end(), place), all.end()) << r;
    }
  }
}

TEST(GeoWorld, SweptVolumeOfStraightAndTurningPaths) {
  World t(kRoom);
  ASSERT_TRUE(t.w);
  // A 0.5 m square robot driving 4 m straight sweeps 4.5 x 0.5.
  geometry::Path2 straight{{geometry::Pose2{1, 1, 0}, geometry::Pose2{5, 1, 0}}};
  EXPECT_NEAR(t.w->scene().swept(straight, -1).area(), 4.5 * 0.5, 1e-9);
  // Turning in place by 90 degrees sweeps the disc of the half-diagonal, approximately.
  geometry::Path2 turn{{geometry::Pose2{5, 3, 0}, geometry::Pose2{5, 3, M_PI / 2}}};
  double r = std::sqrt(0.5) / 2;
  double a = t.w->scene().swept(turn, -1).area();
  EXPECT_GT(a, 0.25);
  EXPECT_LT(a, M_PI * r * r + 1e-6);
  // Carrying a body adds its footprint.
  EXPECT_GT(t.w->scene().swept(straight, 0).area(), 4.5 * 0.5 - 1e-9);
}

// Two rooms, a wall at x = 5 with doorways at y 0.5-1.5 and 4.5-5.5; a crate
// stands in the near one, so the way to q (round the crate, through the
// far doorway) is not the bare robot's route (through the near one).
const std::string kTwoDoors =
    "  workspace rect(0, 0, 10, 6)\n  robot box(0.5, 0.5) at (1, 1)\n"
    "  region west = rect(0, 0, 4.9, 6)\n  region east = rect(5.1, 0, 10, 6)\n"
    "  obstacle rect(4.9, 0, 5.1, 0.5)\n  obstacle rect(4.9, 1.5, 5.1, 4.5)\n  obstacle rect(4.9, 5.5, 5.1, "
    "6)\n"
    "  body crate box(0.4, 0.4) at (5, 1)\n  body q box(0.4, 0.4) at (8, 3)\n  body o box(0.4, 0.4) at (5.6, "
    "5.5)";

TEST(GeoWorld, ParkingKeepsOffThePathsOfTheBodiesLeavingToo) {
  World t(kTwoDoors, "crate, q, o");
  ASSERT_TRUE(t.w);
  // o, beside the far doorway, parked in the west room out of the east one,
  // which q must leave too: not where q will be carried past (the places
  // nearest o are just beside that way).
  ValueId within = t.task->values.set({t.region("west")});
  ValueId avoid = t.task->values.set({t.region("east")});
  std::vector<ValueId> parks = t.seq(t.call("suggest_parking_in", {t.obj("o"), within, avoid, t.start()}));
  ASSERT_FALSE(parks.empty());
  ValueId at_q = t.call("location", {t.obj("q"), t.start()});
  std::vector<ValueId> way = t.seq(t.call("suggest_paths", {t.obj("q"), at_q, t.w->home(), t.start()}));
  ASSERT_EQ(way.size(), 1u);
  ValueId swept = t.call("swept_vol", {way[0]});
  for (ValueId park : parks) EXPECT_EQ(t.call("overlaps_region", {park, swept}), planner::kFalse);
}

TEST(GeoWorld, ParkingGoesWhereTheRobotCarriesTheBodyPastNothing) {
  // A closet 1.6 m wide, b and c side by side in its mouth, a at its
  // closed end with room about it. The places nearest a, in the closet,
  // are reached only once b or c is gone; a is parked where the robot
  // carrying it gets from home without crossing either (with the ranking
  // off, all three were in the closet).
  World t(
      "  workspace rect(0, 0, 10, 6)\n  robot box(0.5, 0.5) at (1, 3)\n"
      "  obstacle rect(3, 1.8, 7.2, 2.2)\n  obstacle rect(3, 3.8, 7.2, 4.2)\n  obstacle rect(7, 2.2, 7.2, "
      "3.8)\n"
      "  body a box(0.4, 0.4) at (6.4, 3)\n  body b box(0.4, 0.4) at (3.5, 2.7)\n  body c box(0.4, 0.4) at "
      "(3.5, 3.3)");
  ASSERT_TRUE(t.w);
  ValueId avoid = t.task->values.set({});
  std::vector<ValueId> parks = t.seq(t.call("suggest_parking", {t.obj("a"), avoid, t.start()}));
  ASSERT_FALSE(parks.empty());
  for (ValueId park : parks) {
    int body = -1;
    Pose2 at;
    ASSERT_TRUE(t.w->scene().footprint_of(park, &body, &at));
    EXPECT_FALSE(at.x > 3 && at.x < 7 && at.y > 2.2 && at.y < 3.8) << at.x << ", " << at.y;
    // And the path there crosses neither b nor c.
    std::vector<ValueId> way = t.seq(t.call("suggest_paths", {t.obj("a"), park, t.w->home(), t.start()}));
    ASSERT_FALSE(way.empty());
    ValueId swept = t.call("swept_vol", {way[0]});
    for (const char* o : {"b", "c"}) {
      EXPECT_FALSE(t.test("overlaps", {t.obj(o), swept})) << o;
    }
  }
}

TEST(GeoWorld, SuggestersAndPrimitives) {
  World t(kRoom);
  ASSERT_TRUE(t.w);
  ValueId home = t.w->home();
  // Placements of a on the shelf: inside it, and clear of c.
  auto shelf = t.seq(t.call("suggest_placements", {t.obj("a"), t.region("shelf"), t.start()}));
  ASSERT_FALSE(shelf.empty());
  for (ValueId p : shelf) {
    EXPECT_TRUE(t.w->scene().region_area(t.region("shelf"))->contains(*t.w->scene().region_area(p)));
    EXPECT_FALSE(t.w->scene().region_area(p)->overlaps(t.w->scene().footprint_region(2)));
  }
  auto places = t.seq(t.call("suggest_placements", {t.obj("a"), t.region("dock"), t.start()}));
  ASSERT_FALSE(places.empty());
  // A footprint of a is its own single placement.
  ValueId loc = t.call("location", {t.obj("a"), t.start()});
  EXPECT_EQ(t.seq(t.call("suggest_placements", {t.obj("a"), loc, t.start()})), std::vector<ValueId>{loc});
  auto to_a = t.seq(t.call("suggest_paths", {t.obj("a"), loc, home, t.start()}));
  ASSERT_EQ(to_a.size(), 1u);
  EXPECT_GT(t.task->values.number(t.call("path_length", {to_a[0]})), 2 * std::hypot(1, 2) - 1e-6);
  // place without holding: refused, nothing changes.
  auto shelf_path = t.seq(t.call("suggest_paths", {t.obj("a"), places[0], home, t.start()}));
  ASSERT_EQ(shelf_path.size(), 1u);
  auto refused = t.w->execute(t.primitive("place", {t.obj("a"), places[0], shelf_path[0]}));
  EXPECT_FALSE(refused.ok);
  EXPECT_EQ(refused.reason, "the robot does not hold 'a'");
  uint64_t v0 = t.w->version();
  // pick then place.
  auto picked = t.w->execute(t.primitive("pick", {t.obj("a"), loc, to_a[0]}));
  ASSERT_TRUE(picked.ok) << picked.reason;
  EXPECT_GT(t.w->version(), v0);
  EXPECT_EQ(t.call("location", {t.obj("a"), t.start()}), planner::kNothing);  // held: nowhere
  EXPECT_FALSE(t.test("in_region", {t.obj("a"), t.region("left")}));
  auto again =
      t.w->execute(t.primitive("pick", {t.obj("b"), t.call("location", {t.obj("b"), t.start()}), to_a[0]}));
  EXPECT_FALSE(again.ok);  // the hand is full
  auto placed = t.w->execute(t.primitive("place", {t.obj("a"), places[0], shelf_path[0]}));
  ASSERT_TRUE(placed.ok) << placed.reason;
  const auto& pa = t.w->scene().bodies[0].pose;
  EXPECT_TRUE(pa.x >= 6.2 && pa.x <= 7.3 && pa.y >= 0.7 && pa.y <= 1.8) << pa.x << ", " << pa.y;
  EXPECT_TRUE(t.test("in_region", {t.obj("a"), t.region("dock")}));
  EXPECT_TRUE(t.test("in_region", {t.obj("a"), places[0]}));
  // wash happens where its operator's In preconditions say (a is in dock,
  // not in left), and needs one; vacuum needs a clear floor.
  EXPECT_EQ(t.w->execute(t.primitive("wash", {t.obj("a")})).reason,
            "wash(a) needs its operator to say where washing happens: a precondition In(a, REGION) over "
            "in_region");
  auto wash_in = [&](const std::string& region) {
    planner::StepInstance s = t.primitive("wash", {t.obj("a")});
    ir::FluentId in(1);  // kTestDomain's In(o, r) = test in_region
    s.pres.emplace_back(
        0, planner::Lit{t.task->atoms.intern(in, {t.obj("a"), t.region(region)}), planner::kTrue});
    return t.w->execute(s);
  };
  EXPECT_TRUE(wash_in("dock").ok) << wash_in("dock").reason;
  EXPECT_EQ(wash_in("left").reason, "'a' is not in left");
  auto vac = t.w->execute(t.primitive("vacuum", {t.region("strip")}));
  EXPECT_FALSE(vac.ok);
  EXPECT_EQ(vac.reason, "cannot vacuum 'strip': 'b' is on the floor");
}

TEST(GeoWorld, PickRefusesABlockedMotion) {
  // b stands between home and a: the path planned against fixed obstacles runs through it.
  World t(
      "  workspace rect(0, 0, 10, 2)\n  robot box(0.5, 0.5) at (1, 1)\n"
      "  body a box(0.4, 0.4) at (8, 1)\n  body b box(0.4, 1.8) at (5, 1)",
      "a, b");
  ASSERT_TRUE(t.w);
  ValueId home = t.w->home();
  ValueId loc = t.call("location", {t.obj("a"), t.start()});
  auto p = t.seq(t.call("suggest_paths", {t.obj("a"), loc, home, t.start()}));
  ASSERT_EQ(p.size(), 1u);
  auto r = t.w->execute(t.primitive("pick", {t.obj("a"), loc, p[0]}));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "the motion hits body 'b' on the way to 'a'");
  ValueId sv = t.call("swept_vol", {p[0]});
  EXPECT_FALSE(t.test("clear_except", {sv, t.task->values.set({t.obj("a")})}));
}

// The refusals every motion passes: through a wall, out of the workspace,
// into a body; a motion clear of all three passes.
TEST(GeoWorld, AMotionIsRefusedThroughAWallOutOfTheWorkspaceAndIntoABody) {
  World t(
      "  workspace rect(0, 0, 10, 4)\n  robot box(0.5, 0.5) at (1, 1)\n  obstacle rect(4.9, 0, 5.1, 2)\n"
      "  body a box(0.4, 0.4) at (8, 3)",
      "a");
  ASSERT_TRUE(t.w);
  auto line = [](double x0, double y0, double x1, double y1) {
    geometry::Path2 p;
    p.poses = {{x0, y0, 0}, {x1, y1, 0}};
    return p;
  };
  std::string why;
  EXPECT_FALSE(t.w->executor().motion_clear(line(1, 1, 8, 1), -1, -1, &why));
  EXPECT_EQ(why, "the motion hits an obstacle");
  EXPECT_FALSE(t.w->executor().motion_clear(line(1, 1, 1, 6), -1, -1, &why));
  EXPECT_EQ(why, "the motion leaves the workspace");
  EXPECT_FALSE(t.w->executor().motion_clear(line(6, 3, 9, 3), -1, -1, &why));
  EXPECT_EQ(why, "the motion hits body 'a'");
  EXPECT_TRUE(t.w->executor().motion_clear(line(6, 3, 9, 3), -1, 0, &why)) << why;
  EXPECT_TRUE(t.w->executor().motion_clear(line(1, 3, 7, 3), -1, -1, &why)) << why;
}

TEST(GeoWorld, SuggestPathsPassesBodiesWhereThereIsRoomAndNotWhereThereIsNone) {
  // Room to pass b: the path goes around it, so nothing need be moved.
  World open(
      "  workspace rect(0, 0, 10, 4)\n  robot box(0.5, 0.5) at (1, 2)\n"
      "  body a box(0.4, 0.4) at (8, 2)\n  body b box(0.4, 0.4) at (5, 2)",
      "a, b");
  ASSERT_TRUE(open.w);
  ValueId loc = open.call("location", {open.obj("a"), open.start()});
  auto p = open.seq(open.call("suggest_paths", {open.obj("a"), loc, open.w->home(), open.start()}));
  ASSERT_EQ(p.size(), 1u);
  ValueId sv = open.call("swept_vol", {p[0]});
  EXPECT_TRUE(open.test("clear_except", {sv, open.task->values.set({open.obj("a")})}));
  // a walled in by fixed obstacles: no path at all, and none suggested.
  World shut(
      "  workspace rect(0, 0, 10, 4)\n  robot box(0.5, 0.5) at (1, 2)\n"
      "  obstacle rect(6, 0, 6.2, 4)\n  body a box(0.4, 0.4) at (8, 2)",
      "a");
  ASSERT_TRUE(shut.w);
  loc = shut.call("location", {shut.obj("a"), shut.start()});
  EXPECT_TRUE(
      shut.seq(shut.call("suggest_paths", {shut.obj("a"), loc, shut.w->home(), shut.start()})).empty());
}

// Random worlds: a few boxes scattered among a few obstacles.
TEST(GeoWorld, RandomWorldProperties) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.8, 9.2), uy(0.8, 5.2);
  int checked_parkings = 0, checked_paths = 0, placed = 0, checked_overlaps = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::string block =
        "  workspace rect(0, 0, 10, 6)\n  robot box(0.5, 0.5) at (0.5, 0.5)\n  region zone = rect(6, 0, 10, "
        "6)\n";
    std::vector<std::pair<double, double>> placed_at;
    auto far = [&](double x, double y, double d) {
      for (auto& [px, py] : placed_at)
        if (std::hypot(px - x, py - y) < d) return false;
      return std::hypot(x - 0.5, y - 0.5) > 1.2;
    };
    for (int k = 0; k < 2; ++k) {
      double x = ux(rng), y = uy(rng);
      if (!far(x, y, 1.5)) continue;
      placed_at.push_back({x, y});
      block += "  obstacle rect(" + std::to_string(x - 0.3) + ", " + std::to_string(y - 0.3) + ", " +
               std::to_string(x + 0.3) + ", " + std::to_string(y + 0.3) + ")\n";
    }
    std::string objs;
    for (int k = 0; k < 4; ++k) {
      double x = ux(rng), y = uy(rng);
      if (!far(x, y, 1.0)) continue;
      placed_at.push_back({x, y});
      std::string n = "o" + std::to_string(k);
      objs += (objs.empty() ? "" : ", ") + n;
      block += "  body " + n + " box(0.4, 0.3) at (" + std::to_string(x) + ", " + std::to_string(y) + ")\n";
    }
    if (objs.empty()) continue;
    World t(block, objs);
    ASSERT_TRUE(t.w) << block;
    ValueId home = t.w->home();
    const auto& bodies = t.w->scene().bodies;
    for (size_t o = 0; o < bodies.size(); ++o) {
      ValueId ov = t.task->object_values[o];
      ValueId avoid = t.task->values.set({t.region("zone")});
      for (ValueId park : t.seq(t.call("suggest_parking", {ov, avoid, t.start()}))) {
        ++checked_parkings;
        // Never in the avoided zone, on an obstacle or on another body; inside the workspace.
        const geometry::Region* area = t.w->scene().region_area(park);
        ASSERT_NE(area, nullptr);
        EXPECT_NEAR(area->area(), 0.4 * 0.3, 1e-9);
        EXPECT_EQ(t.call("overlaps_region", {park, t.region("zone")}), planner::kFalse);
        EXPECT_FALSE(area->overlaps(t.w->scene().layout.obstacles));
        EXPECT_TRUE(t.w->scene().layout.workspace.contains(*area));
        for (size_t q = 0; q < bodies.size(); ++q) {
          if (q != o) {
            EXPECT_FALSE(area->overlaps(t.w->scene().footprint_region(static_cast<int>(q))));
          }
        }
      }
      ValueId loc = t.call("location", {ov, t.start()});
      auto paths = t.seq(t.call("suggest_paths", {ov, loc, home, t.start()}));
      for (ValueId p : paths) {
        ++checked_paths;
        // Clear of fixed obstacles when re-checked at 2 mm, and so is its swept area.
        EXPECT_TRUE(t.w->executor().path_clear_of_fixed(p, 0.002));
        const geometry::Region* sv = t.w->scene().region_area(t.call("swept_vol", {p}));
        ASSERT_NE(sv, nullptr);
        EXPECT_FALSE(sv->overlaps(t.w->scene().layout.obstacles));
        EXPECT_TRUE(t.w->scene().layout.workspace.contains(*sv));
        // The overlaps test (doubles first, CGAL only at contact) agrees with CGAL's.
        uint32_t svh = t.handle(t.call("swept_vol", {p}));
        for (size_t q = 0; q < bodies.size(); ++q) {
          ++checked_overlaps;
          EXPECT_EQ(t.w->belief_state().overlaps(static_cast<int>(q), svh),
                    t.w->scene().footprint_region(static_cast<int>(q)).overlaps(*sv));
        }
      }
      // Pick it and put it in the zone, where a placement is suggested.
      if (paths.empty()) continue;
      auto picked = t.w->execute(t.primitive("pick", {ov, loc, paths[0]}));
      if (!picked.ok) {
        EXPECT_NE(picked.reason.find("hits body"), std::string::npos) << "pick: " << picked.reason;
        continue;
      }
      auto spots = t.seq(t.call("suggest_placements", {ov, t.region("zone"), t.start()}));
      ASSERT_FALSE(spots.empty());
      auto to_spot = t.seq(t.call("suggest_paths", {ov, spots[0], home, t.start()}));
      ASSERT_FALSE(to_spot.empty());
      auto put = t.w->execute(t.primitive("place", {ov, spots[0], to_spot[0]}));
      if (!put.ok) {
        // Only another body in the way may stop it; the robot still holds ov, so this world ends.
        EXPECT_NE(put.reason.find("hits body"), std::string::npos) << put.reason;
        break;
      }
      ++placed;
      EXPECT_TRUE(t.test("in_region", {ov, t.region("zone")}));
    }
  }
  EXPECT_GT(checked_parkings, 10);
  EXPECT_GT(checked_paths, 5);
  EXPECT_GT(checked_overlaps, 10);
  EXPECT_GE(placed, 3);
}

TEST(GeoWorld, StartStateIsChecked) {
  World overlap(
      "  workspace rect(0, 0, 4, 4)\n  robot box(0.5, 0.5) at (0.5, 0.5)\n"
      "  body a box(1, 1) at (2, 2)\n  body b box(1, 1) at (2.5, 2)",
      "a, b");
  EXPECT_FALSE(overlap.w);
  ASSERT_EQ(overlap.issues.size(), 1u);
  EXPECT_EQ(overlap.issues[0].message, "bodies 'a' and 'b' overlap at the start");
  World outside(
      "  workspace rect(0, 0, 4, 4)\n  robot box(0.5, 0.5) at (0.5, 0.5)\n  body a box(1, 1) at (3.8, 2)",
      "a");
  ASSERT_EQ(outside.issues.size(), 1u);
  EXPECT_EQ(outside.issues[0].message, "body 'a' is not inside the workspace");
  World robot(
      "  workspace rect(0, 0, 4, 4)\n  robot box(0.5, 0.5) at (2, 2)\n  obstacle rect(1.9, 1.9, 3, 3)", "a");
  ASSERT_EQ(robot.issues.size(), 1u);
  EXPECT_EQ(robot.issues[0].message, "the robot collides with an obstacle at its home pose");
}

}  // namespace
}  // namespace hpn::stdlib

namespace hpn::stdlib {
namespace {

// docs/builtins.md lists every built-in with exactly the registry's signature.
TEST(BuiltinsDoc, EveryBuiltinIsDocumented) {
  std::ifstream in(HPN_SOURCE_DIR "/docs/builtins.md");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  ASSERT_FALSE(doc.empty());
  size_t rows = 0;
  for (const auto& b : builtin_signatures()) {
    std::string sig = "(";
    for (size_t i = 0; i < b.params.size(); ++i)
      sig += (i ? ", " : "") + b.params[i].name + ": " + b.params[i].type;
    sig += ")";
    if (!b.result.empty()) sig += " -> " + b.result;
    std::string row =
        "| `" + b.name + "` | " + ir::builtin_kind_name(b.kind) + " | `" + sig + "` | " + b.doc + " |";
    EXPECT_NE(doc.find(row), std::string::npos) << "missing or different in docs/builtins.md:\n" << row;
    ++rows;
  }
  // And nothing documented that the registry lacks.
  size_t documented = 0;
  for (size_t at = doc.find("\n| `"); at != std::string::npos; at = doc.find("\n| `", at + 1)) ++documented;
  EXPECT_EQ(documented, rows);
}

}  // namespace
}  // namespace hpn::stdlib
