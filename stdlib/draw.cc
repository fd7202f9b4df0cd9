// The SVG drawing of worlds and runs.
#include "stdlib/draw.h"

#include <fstream>

#include "geometry/svg.h"
#include "stdlib/geo_world.h"

namespace hpn::stdlib {

namespace {
// A partially observed world: the prior of each uncertain body (each pose a
// footprint faded by its weight, a Gaussian's circle of two deviations),
// and after a run its final belief, in another colour, where it is still
// uncertain.
void draw_belief(const ir::Module& m, const GeometricWorld& g, bool after_run, geometry::Svg* svg) {
  using geometry::Style;
  for (const auto& b : m.problem.world.bodies) {
    if (!b.uncertain()) continue;
    size_t o = b.object.index();
    const auto& shape = g.scene().initial[o].shape;
    auto mode = [&](double x, double y, double sigma, double w, const char* colour) {
      svg->polygon(geometry::transformed(shape, Pose2{x, y, b.pose.theta}),
                   Style{colour, colour, 0.012, 0.15 + 0.5 * w, true});
      if (sigma > 0) svg->circle(geometry::Vec2(x, y), 2 * sigma, Style{"none", colour, 0.012, 0.9, true});
    };
    if (b.prior.empty()) mode(b.pose.x, b.pose.y, b.sigma, 1, "#8ecae6");
    for (const auto& c : b.prior) mode(c.pose.x, c.pose.y, 0, c.p, "#8ecae6");
    if (!after_run || g.scene().bodies[o].held || !g.belief_state().beliefs()[o].uncertain()) continue;
    for (const auto& md : g.belief_state().beliefs()[o].modes)
      mode(md.mean.x(), md.mean.y(), md.sigma, md.w, "#9b5de5");
  }
}
}  // namespace

DrawResult draw_svg(const ir::Module& m, const GeometricWorld* g, const planner::RunResult* run,
                    const std::string& path) {
  if (!g) return DrawResult::kNoWorld;
  using geometry::Style;
  geometry::Box2 view = g->scene().layout.workspace.bounds();
  view.lo -= geometry::Vec2(0.5, 0.5);
  view.hi += geometry::Vec2(0.5, 0.5);
  geometry::Svg svg(view);
  svg.title(m.name(m.problem.name) + " (" + m.name(m.domain_name) + ")");
  svg.region(g->scene().layout.workspace, Style{"#fafafa", "#222", 0.03, 1, false});
  static const char* colours[] = {"#ffd166", "#06d6a0", "#118ab2", "#ef476f", "#8338ec", "#fb8500"};
  const auto& regions = m.problem.world.regions;
  for (size_t i = 0; i < regions.size(); ++i) {
    geometry::Polygon2 p;
    for (const auto& v : regions[i].area.pts) p.pts.emplace_back(v.x, v.y);
    svg.polygon(p, Style{colours[i % 6], colours[i % 6], 0.02, 0.35, false});
    geometry::Box2 rb = geometry::bounds(p);  // label along the top edge, clear of bodies
    svg.label(geometry::Vec2((rb.lo.x() + rb.hi.x()) / 2, rb.hi.y() - 0.15), m.name(regions[i].name), 0.2,
              "#333");
  }
  svg.region(g->scene().layout.obstacles, Style{"#555", "#333", 0.01, 1, false});
  if (run) {
    for (const auto& e : g->executor().executed()) {
      svg.region(g->scene().swept(e.path, e.carried), Style{"#f4a261", "none", 0.0, 0.15, false});
    }
    for (const auto& e : g->executor().executed()) {
      svg.path(e.path, Style{"none", e.carried >= 0 ? "#e76f51" : "#264653", 0.025, 0.8, e.carried < 0});
    }
  }
  const auto& start = g->scene().initial;
  const auto& now = g->scene().bodies;
  if (g->belief_state().belief()) draw_belief(m, *g, run != nullptr, &svg);
  for (size_t o = 0; o < now.size(); ++o) {
    if (!start[o].present) continue;
    std::string name = m.name(m.problem.objects[o].name);
    if (run && !g->belief_state().belief()) {
      svg.polygon(geometry::transformed(start[o].shape, start[o].pose), Style{"none", "#888", 0.02, 1, true});
    }
    if (now[o].held) continue;
    // Where the body truly is (docs/belief.md: not where it is believed).
    auto shape = geometry::transformed(
        now[o].shape, g->belief_state().belief() ? g->belief_state().truth()[o] : now[o].pose);
    svg.polygon(shape, Style{"#8ecae6", "#023047", 0.02, 1, false});
    svg.label(geometry::centroid(shape), name, 0.2, "#023047");
  }
  const auto& ws = m.problem.world;
  geometry::Polygon2 robot;
  for (const auto& v : ws.robot_shape.pts) robot.pts.emplace_back(v.x, v.y);
  const ir::Pose& h = ws.has_home ? ws.home : ws.robot_pose;
  svg.polygon(geometry::transformed(robot, geometry::Pose2{h.x, h.y, h.theta}),
              Style{"none", "#d62828", 0.03, 1, false});
  svg.label(geometry::Vec2(h.x, h.y), "robot", 0.16, "#d62828");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << svg.str();
  return out ? DrawResult::kOk : DrawResult::kCannotWrite;
}

}  // namespace hpn::stdlib
