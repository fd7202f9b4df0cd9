// The drawing: its size follows the workspace, and body labels in clutter
// stay off every other body, every obstacle and every other label.
#include "stdlib/draw.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "stdlib/draw_labels.h"
#include "stdlib/testing.h"

namespace hpn::stdlib {
namespace {

using geometry::Box2;
using geometry::Polygon2;
using geometry::Vec2;

Polygon2 square(double x, double y, double half) {
  return geometry::rectangle(Box2{Vec2(x - half, y - half), Vec2(x + half, y + half)});
}

bool meet(const Box2& a, const Box2& b) {
  return a.lo.x() < b.hi.x() && b.lo.x() < a.hi.x() && a.lo.y() < b.hi.y() && b.lo.y() < a.hi.y();
}

// 30 bodies of 6 cm, 10 cm apart in a 1 m square with a wall beside them:
// no name fits inside one, so each goes beside (clear of everything) or,
// once the room beside is taken, into the legend.
TEST(Draw, LabelsInClutterMeetNothing) {
  std::vector<Polygon2> bodies;
  bodies.reserve(30);
  for (int row = 0; row < 5; ++row) {
    for (int column = 0; column < 6; ++column)
      bodies.push_back(square(0.2 + 0.1 * column, 0.2 + 0.1 * row, 0.03));
  }
  const geometry::Region wall = geometry::Region::from_polygon(square(0.9, 0.5, 0.05));
  const Box2 area{Vec2(0, 0), Vec2(1, 1)};
  LabelPlacer placer(area, wall, bodies, 0.03);
  std::vector<Box2> boxes;
  int beside = 0, legend = 0;
  for (size_t i = 0; i < bodies.size(); ++i) {
    std::string name = "box" + std::to_string(i);  // wider than a body
    PlacedLabel l = placer.place(i, name);
    if (l.where == PlacedLabel::Where::kLegend) {
      EXPECT_EQ(l.number, ++legend);
      continue;
    }
    ASSERT_EQ(l.where, PlacedLabel::Where::kBeside) << name;  // no name fits in 6 cm
    ++beside;
    Box2 b = placer.text_box(l.at, name.size());
    EXPECT_TRUE(b.lo.x() >= 0 && b.lo.y() >= 0 && b.hi.x() <= 1 && b.hi.y() <= 1) << name;
    for (const Polygon2& q : bodies) EXPECT_FALSE(meet(b, geometry::bounds(q))) << name << " meets a body";
    EXPECT_FALSE(meet(b, geometry::bounds(square(0.9, 0.5, 0.05)))) << name << " meets the wall";
    for (const Box2& o : boxes) EXPECT_FALSE(meet(b, o)) << name << " meets another label";
    boxes.push_back(b);
    // The leader ends on the body's box.
    Box2 own = geometry::bounds(bodies[i]);
    EXPECT_TRUE(l.leader.x() >= own.lo.x() - 1e-12 && l.leader.x() <= own.hi.x() + 1e-12 &&
                l.leader.y() >= own.lo.y() - 1e-12 && l.leader.y() <= own.hi.y() + 1e-12);
  }
  EXPECT_GT(beside, 0);
  EXPECT_EQ(beside + legend, 30);
}

// A region's label stays inside the region, off the obstacle that fills the
// L's corner and off a body on its top edge; two regions drawn on the same
// rectangle get labels that do not meet.
TEST(Draw, RegionLabelsStayInsideAndApart) {
  const Polygon2 ell{{Vec2(0, 0), Vec2(6, 0), Vec2(6, 2), Vec2(2, 2), Vec2(2, 8), Vec2(0, 8)}};
  const Polygon2 corner = geometry::rectangle(Box2{Vec2(2.1, 2.1), Vec2(6, 8)});
  const geometry::Region obstacle = geometry::Region::from_polygon(corner);
  const std::vector<Polygon2> bodies = {square(1, 7.7, 0.25)};
  LabelPlacer placer(Box2{Vec2(0, 0), Vec2(8, 8)}, obstacle, bodies, 0.2);
  const double font = 0.25;
  auto box_at = [&](const Vec2& c, const std::string& text) {
    Vec2 half(0.5 * 0.62 * font * static_cast<double>(text.size()), 0.5 * font);
    return Box2{c - half, c + half};
  };
  Box2 b = box_at(placer.place_region(ell, "ell", font), "ell");
  for (const Vec2& q : {b.lo, b.hi, Vec2(b.lo.x(), b.hi.y()), Vec2(b.hi.x(), b.lo.y())})
    EXPECT_GE(geometry::clearance_inside(ell, {}, q), 0) << q.transpose();
  EXPECT_FALSE(meet(b, geometry::bounds(corner)));
  EXPECT_FALSE(meet(b, geometry::bounds(bodies[0])));
  const Polygon2 shared = geometry::rectangle(Box2{Vec2(6.5, 6), Vec2(7.9, 7.9)});
  Box2 washer = box_at(placer.place_region(shared, "washer", font), "washer");
  Box2 storage = box_at(placer.place_region(shared, "storage", font), "storage");
  EXPECT_FALSE(meet(washer, storage));
}

TEST(Draw, ANameThatFitsStaysInsideItsBody) {
  LabelPlacer placer(Box2{Vec2(0, 0), Vec2(4, 4)}, geometry::Region(), {square(2, 2, 0.5)}, 0.1);
  PlacedLabel l = placer.place(0, "box");
  EXPECT_EQ(l.where, PlacedLabel::Where::kInside);
  EXPECT_NEAR(l.at.x(), 2, 1e-9);
  EXPECT_NEAR(l.at.y(), 2, 1e-9);
}

// The drawing's longer side is 800 pixels whatever the workspace's size,
// and it has a viewBox.
TEST(Draw, TheSizeFollowsTheWorkspace) {
  for (double side : {2.0, 40.0}) {
    std::ostringstream block;
    block << "  workspace rect(0, 0, " << side << ", " << side / 2
          << ")\n  robot box(0.2, 0.2) at (0.5, 0.5)\n"
          << "  body a box(0.1, 0.1) at (1, 0.5)";
    TestWorld t(block.str(), "a");
    ASSERT_TRUE(t.w);
    std::string path = ::testing::TempDir() + "/draw_" + std::to_string(static_cast<int>(side)) + ".svg";
    ASSERT_EQ(draw_svg(t.task->module, t.w, nullptr, path), DrawResult::kOk);
    std::ifstream in(path);
    std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::smatch mt;
    ASSERT_TRUE(std::regex_search(svg, mt, std::regex("width=\"([0-9.]+)\" height=\"([0-9.]+)\" viewBox=")));
    EXPECT_NEAR(std::stod(mt[1]), 800, 0.01) << side;
    EXPECT_NEAR(std::stod(mt[2]), 800 * (side / 2 + 0.08 * side) / (side * 1.08), 0.05) << side;
    std::remove(path.c_str());
  }
}

}  // namespace
}  // namespace hpn::stdlib
