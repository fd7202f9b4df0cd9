// Suggesters::plan_in_moving_order (geo_order.cc): the pick paths of a
// cluster of bodies, planned together, reach every body and leave no two
// bodies each in the other's way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "geometry/motion.h"
#include "stdlib/testing.h"

namespace hpn::stdlib {
namespace {

// The bodies to move before q: those the robot meets standing to grasp q,
// and those the robot carrying q meets along its path (tested here, pose by
// pose every 5 mm, not with the suggesters' own code).
std::vector<int> before(const Scene& s, size_t q) {
  std::vector<int> out = s.movable.collisions(
      s.robot_footprint(-1), s.grasp_pose(static_cast<int>(q), s.bodies[q].pose), {static_cast<int>(q)});
  const Path2* path = s.known_path_to(q);
  if (!path) return out;
  for (const Pose2& at : geometry::densify(*path, 0.005, 0.01).poses) {
    for (int hit : s.movable.collisions(s.robot_footprint(static_cast<int>(q)), at, {static_cast<int>(q)}))
      if (std::find(out.begin(), out.end(), hit) == out.end()) out.push_back(hit);
  }
  return out;
}

// Is there an order of the bodies in which each comes after all it needs
// moved first (Kahn's algorithm)?
bool ordered(const std::vector<std::vector<int>>& needs) {
  std::vector<bool> done(needs.size(), false);
  for (size_t placed = 0; placed < needs.size();) {
    bool any = false;
    for (size_t q = 0; q < needs.size(); ++q) {
      if (done[q]) continue;
      if (std::all_of(needs[q].begin(), needs[q].end(),
                      [&](int p) { return done[static_cast<size_t>(p)]; })) {
        done[q] = true;
        ++placed;
        any = true;
      }
    }
    if (!any) return false;
  }
  return true;
}

TEST(MovingOrder, ACornersClutterGetsPathsInOneOrder) {
  // Sixteen 10 cm boxes 5 cm apart in the far corner: the 20 cm robot
  // passes between none of them, so it must clear them from outside in.
  std::string block = "  workspace rect(0, 0, 2, 2)\n  robot box(0.2, 0.2) at (0.25, 0.25)\n";
  std::string objects;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      char line[96];
      std::snprintf(line, sizeof line, "  body o%d box(0.1, 0.1) at (%.2f, %.2f)\n", 4 * i + j,
                    1.9 - 0.15 * i, 0.1 + 0.15 * j);
      block += line;
      objects += (objects.empty() ? "o" : ", o") + std::to_string(4 * i + j);
    }
  }
  TestWorld t(block, objects);
  ASSERT_TRUE(t.w);
  const std::vector<int> order = t.w->suggesters().plan_in_moving_order();
  EXPECT_TRUE(t.w->suggesters().plan_in_moving_order().empty());  // once per scene version
  const Scene& s = t.w->scene();
  ASSERT_EQ(order.size(), s.bodies.size());
  std::vector<std::vector<int>> needs(s.bodies.size());
  for (size_t k = 0; k < order.size(); ++k) {
    const auto q = static_cast<size_t>(order[k]);
    ASSERT_TRUE(s.known_path_to(q)) << s.name(order[k]);
    needs[q] = before(s, q);
    for (int p : needs[q]) {
      EXPECT_NE(std::find(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), p),
                order.begin() + static_cast<std::ptrdiff_t>(k))
          << s.name(order[k]) << " needs " << s.name(p) << " moved first, which comes after it";
    }
  }
  EXPECT_TRUE(ordered(needs));
  // The corner's box is reached across others; the one nearest home is not.
  EXPECT_FALSE(needs[0].empty());
  EXPECT_TRUE(needs[12].empty());
}

}  // namespace
}  // namespace hpn::stdlib
