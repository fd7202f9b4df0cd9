// Properties of suggest_placements over random bodies and regions (boxes,
// convex and concave polygons; exact fits, turned fits, fits with room to
// spare, and no fit): every placement returned lies inside its region as
// in_region judges it, and when a fit exists (by construction, or by the
// exact rectangle-in-rectangle condition) some placement is returned; when
// none is returned the reason says why. Placements found are then executed:
// the robot picks the body, turns with it and puts it down there.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "geometry/types.h"
#include "stdlib/geo_world.h"
#include "stdlib/testing.h"

namespace hpn::stdlib {
namespace {

using geometry::Polygon2;
using geometry::Pose2;
using geometry::Vec2;

std::string area(const Polygon2& p) {
  std::ostringstream s;
  s.precision(17);
  s << "polygon(";
  for (size_t i = 0; i < p.pts.size(); ++i)
    s << (i ? ", " : "") << "(" << p.pts[i].x() << ", " << p.pts[i].y() << ")";
  s << ")";
  return s.str();
}

Polygon2 box(double w, double h) { return geometry::rectangle({Vec2(-w / 2, -h / 2), Vec2(w / 2, h / 2)}); }

// A body shape around its origin: a box, a convex polygon, or an L.
Polygon2 random_shape(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> u(0.25, 0.9);
  if (kind == 0) return box(u(rng), u(rng));
  if (kind == 1) {
    std::vector<Vec2> pts;
    std::uniform_real_distribution<double> a(0, 2 * M_PI);
    double r = u(rng) / 2;
    for (int k = 0; k < 7; ++k) {
      double t = a(rng);
      pts.emplace_back(r * std::cos(t), r * std::sin(t) * 0.8);
    }
    Polygon2 hull = geometry::convex_hull(pts);
    Vec2 c = geometry::centroid(hull);
    for (auto& p : hull.pts) p -= c;
    return hull;
  }
  double w = u(rng), h = u(rng), t = 0.12;
  Polygon2 l{{Vec2(0, 0), Vec2(w, 0), Vec2(w, t), Vec2(t, t), Vec2(t, h), Vec2(0, h)}};
  for (auto& p : l.pts) p -= Vec2(w / 2, h / 2);
  return l;
}

struct Case {
  std::string name;
  Polygon2 shape;
  Pose2 start;
  Polygon2 region;  // in the world
  bool fits;        // known to fit
  bool no_fit;      // known not to fit
};

struct Result {
  std::vector<planner::ValueId> placements;
  std::string reason;
};

class Placing {
 public:
  explicit Placing(const Case& c) {
    std::ostringstream w;
    w.precision(17);
    w << "  workspace rect(0, 0, 10, 10)\n  robot box(0.2, 0.2) at (5, 8.6)\n"
      << "  region target = " << area(c.region) << "\n"
      << "  body a " << area(c.shape) << " at (" << c.start.x << ", " << c.start.y << ", " << c.start.theta
      << ")\n";
    t = std::make_unique<TestWorld>(w.str(), "a");
  }
  Result suggest() {
    Result r;
    auto call = t->w->call(t->builtin("suggest_placements"), {t->obj("a"), t->region("target"), t->start()});
    EXPECT_TRUE(call.ok) << call.error;
    r.placements = t->seq(call.value);
    r.reason = call.note;
    return r;
  }
  std::unique_ptr<TestWorld> t;
};

// A p x q rectangle fits an a x b one (p >= q, a >= b) at some orientation
// and position iff p <= a and q <= b, or p > a and
// b >= (2pqa + (p^2 - q^2) sqrt(p^2 + q^2 - a^2)) / (p^2 + q^2) (Carver).
bool rectangle_fits(double p, double q, double a, double b, bool* only_tilted) {
  if (p < q) std::swap(p, q);
  if (a < b) std::swap(a, b);
  *only_tilted = false;
  if (p <= a + 1e-12 && q <= b + 1e-12) return true;
  if (p <= a || q > b) return false;
  double s = p * p + q * q - a * a;
  if (s < 0) return false;
  bool fits = b >= (2 * p * q * a + (p * p - q * q) * std::sqrt(s)) / (p * p + q * q);
  *only_tilted = fits;
  return fits;
}

std::vector<Case> cases() {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> ux(6.5, 8.0), uy(3.5, 6.0), turn(-M_PI, M_PI), spare(0.0, 0.05);
  std::uniform_int_distribution<int> kind(0, 2), quarter(0, 3);
  std::vector<Case> out;
  for (int i = 0; i < 36; ++i) {
    Case c;
    int k = kind(rng);
    c.shape = random_shape(rng, k);
    c.start = Pose2{2.2, 2.2, i % 3 == 0 ? turn(rng) : 0.0};
    // The region is the body's shape at a pose, grown by a spare margin
    // (none: an exact fit) when convex; turned by a quarter turn from the
    // start, or by any angle.
    double theta = i % 2 == 0 ? c.start.theta + quarter(rng) * M_PI / 2 : turn(rng);
    double margin = i % 4 < 2 ? 0.0 : spare(rng);
    Polygon2 grown = k == 2 ? c.shape : geometry::inflate_convex(c.shape, margin);
    Pose2 at{ux(rng), uy(rng), theta};
    c.region = geometry::transformed(grown, at);
    c.fits = true;
    c.no_fit = false;
    c.name = "fit kind=" + std::to_string(k) + " margin=" + std::to_string(margin) +
             " turn=" + std::to_string(theta);
    out.push_back(c);
    // The body's own shape shrunk by 3% about its centroid, at the same
    // pose: smaller in area than the body, so nothing fits.
    Case n = c;
    Polygon2 small = c.shape;
    Vec2 m = geometry::centroid(small);
    for (auto& p : small.pts) p = m + 0.97 * (p - m);
    n.region = geometry::transformed(small, at);
    n.fits = false;
    n.no_fit = true;
    n.name = "no fit, " + c.name;
    out.push_back(n);
  }
  // Boxes in axis-aligned boxes of random sizes, judged by Carver's condition.
  std::uniform_real_distribution<double> side(0.2, 1.2);
  for (int i = 0; i < 24; ++i) {
    Case c;
    double p = side(rng), q = side(rng), a = side(rng), b = side(rng);
    c.shape = box(p, q);
    c.start = Pose2{2.2, 2.2, 0};
    double x = ux(rng), y = uy(rng);
    c.region = geometry::rectangle({Vec2(x - a / 2, y - b / 2), Vec2(x + a / 2, y + b / 2)});
    bool only_tilted = false;
    bool fits = rectangle_fits(p, q, a, b, &only_tilted);
    // Fits at a tilt alone are not sought (docs/builtins.md): neither required nor excluded.
    c.fits = fits && !only_tilted;
    c.no_fit = !fits;
    c.name = "box " + std::to_string(p) + "x" + std::to_string(q) + " in " + std::to_string(a) + "x" +
             std::to_string(b);
    out.push_back(c);
  }
  // Boxes in a concave region, an L of two arms: a box fits when it fits
  // an arm lengthwise (other fits, tilted across the corner, are not judged).
  std::uniform_real_distribution<double> arm(0.3, 0.7), reach(0.8, 1.6);
  for (int i = 0; i < 12; ++i) {
    Case c;
    double p = side(rng), q = side(rng) * 0.6, w = arm(rng), l = reach(rng);
    c.shape = box(p, q);
    c.start = Pose2{2.2, 2.2, 0};
    Polygon2 ell{{Vec2(0, 0), Vec2(l, 0), Vec2(l, w), Vec2(w, w), Vec2(w, l), Vec2(0, l)}};
    c.region = geometry::transformed(ell, Pose2{ux(rng) - 0.6, uy(rng) - 0.6, i % 2 ? 0.0 : turn(rng)});
    double lo = std::min(p, q), hi = std::max(p, q);
    c.fits = lo <= w && hi <= l;
    c.no_fit = lo > l;  // wider than the L's whole extent
    c.name = "box " + std::to_string(p) + "x" + std::to_string(q) + " in an L of arms " + std::to_string(w) +
             "x" + std::to_string(l);
    out.push_back(c);
  }
  return out;
}

TEST(Placements, RandomBodiesAndRegions) {
  int found = 0, refused = 0, executed = 0;
  std::vector<Case> all = cases();
  for (size_t i = 0; i < all.size(); ++i) {
    const Case& c = all[i];
    SCOPED_TRACE(c.name);
    Placing w(c);
    ASSERT_TRUE(w.t->w) << (w.t->issues.empty() ? "" : w.t->issues[0].message);
    Result r = w.suggest();
    TestWorld& t = *w.t;
    for (planner::ValueId p : r.placements) {
      // in_region's own containment: the region grown by its 1e-6 tolerance.
      EXPECT_EQ(t.call("contains", {t.region("target"), p}), planner::kTrue);
    }
    if (c.fits) {
      EXPECT_FALSE(r.placements.empty()) << r.reason;
    }
    if (c.no_fit) {
      EXPECT_TRUE(r.placements.empty());
      EXPECT_NE(r.reason.find("a ("), std::string::npos) << r.reason;
      EXPECT_NE(r.reason.find("fits no placement inside target"), std::string::npos) << r.reason;
    }
    if (r.placements.empty()) {
      ++refused;
      continue;
    }
    ++found;
    if (i % 3 != 0) continue;
    // Pick the body and put it down there: the robot turns with it.
    planner::ValueId home = t.w->home();
    planner::ValueId loc = t.call("location", {t.obj("a"), t.start()});
    auto to_a = t.seq(t.call("suggest_paths", {t.obj("a"), loc, home, t.start()}));
    auto to_p = t.seq(t.call("suggest_paths", {t.obj("a"), r.placements[0], home, t.start()}));
    ASSERT_EQ(to_a.size(), 1u);
    ASSERT_EQ(to_p.size(), 1u);
    auto picked = t.w->execute(t.primitive("pick", {t.obj("a"), loc, to_a[0]}));
    ASSERT_TRUE(picked.ok) << picked.reason;
    auto placed = t.w->execute(t.primitive("place", {t.obj("a"), r.placements[0], to_p[0]}));
    ASSERT_TRUE(placed.ok) << placed.reason;
    EXPECT_TRUE(t.test("in_region", {t.obj("a"), t.region("target")}));
    ++executed;
  }
  EXPECT_GT(found, 40);
  EXPECT_GT(refused, 36);
  EXPECT_GT(executed, 10);
}

TEST(Placements, ExplainsARegionOutsideTheWorkspace) {
  Case c{"outside", box(0.5, 0.5), Pose2{2, 2, 0}, geometry::rectangle({Vec2(12, 12), Vec2(13, 13)}),
         false,     true};
  // The workspace is given, so the region may lie beyond it.
  Placing w(c);
  ASSERT_TRUE(w.t->w);
  Result r = w.suggest();
  EXPECT_TRUE(r.placements.empty());
  EXPECT_EQ(r.reason, "target lies outside the workspace");
}

TEST(Placements, TurnedPlacementKeepsItsOrientation) {
  // A 1 x 1 square and a slot that is the same square turned by 45 degrees,
  // 2 cm to spare: only the turned body fits, and it stays turned.
  Polygon2 slot = geometry::transformed(box(1.02, 1.02), Pose2{7, 5, M_PI / 4});
  Case c{"diamond", box(1, 1), Pose2{2.2, 2.2, 0}, slot, true, false};
  Placing w(c);
  ASSERT_TRUE(w.t->w);
  Result r = w.suggest();
  ASSERT_FALSE(r.placements.empty()) << r.reason;
  TestWorld& t = *w.t;
  planner::ValueId home = t.w->home();
  planner::ValueId loc = t.call("location", {t.obj("a"), t.start()});
  auto to_a = t.seq(t.call("suggest_paths", {t.obj("a"), loc, home, t.start()}));
  auto to_p = t.seq(t.call("suggest_paths", {t.obj("a"), r.placements[0], home, t.start()}));
  ASSERT_TRUE(t.w->execute(t.primitive("pick", {t.obj("a"), loc, to_a[0]})).ok);
  auto placed = t.w->execute(t.primitive("place", {t.obj("a"), r.placements[0], to_p[0]}));
  ASSERT_TRUE(placed.ok) << placed.reason;
  double turned = std::fmod(std::fabs(t.w->scene().bodies[0].pose.theta), M_PI / 2);
  EXPECT_NEAR(turned, M_PI / 4, 1e-9);
  // The robot ended its path turned too: it carries the body rigidly.
  const auto* path = t.w->scene().path_of(to_p[0]);
  ASSERT_NE(path, nullptr);
  EXPECT_NEAR(std::fmod(std::fabs(path->poses.back().theta), M_PI / 2), M_PI / 4, 1e-9);
}

}  // namespace
}  // namespace hpn::stdlib
