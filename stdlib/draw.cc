// The SVG drawing of worlds and runs, scaled so that its longer side is
// about kPixels, with the bodies' labels placed by draw_labels.h.
#include "stdlib/draw.h"

#include <algorithm>
#include <fstream>

#include "geometry/svg.h"
#include "stdlib/draw_labels.h"
#include "stdlib/geo_world.h"

namespace hpn::stdlib {

namespace {
// A partially observed world: the prior of each uncertain body (each pose a
// footprint faded by its weight, a Gaussian's circle of two deviations),
// and after a run its final belief, in another colour, where it is still
// uncertain.
void draw_belief(const ir::Module& m, const GeometricWorld& g, bool after_run, double stroke,
                 geometry::Svg* svg) {
  using geometry::Style;
  for (const auto& b : m.problem.world.bodies) {
    if (!b.uncertain()) continue;
    size_t o = b.object.index();
    const auto& shape = g.scene().initial[o].shape;
    auto mode = [&](double x, double y, double sigma, double w, const char* colour) {
      svg->polygon(geometry::transformed(shape, Pose2{x, y, b.pose.theta}),
                   Style{colour, colour, stroke, 0.15 + 0.5 * w, true});
      if (sigma > 0) svg->circle(geometry::Vec2(x, y), 2 * sigma, Style{"none", colour, stroke, 0.9, true});
    };
    if (b.prior.empty()) mode(b.pose.x, b.pose.y, b.sigma, 1, "#8ecae6");
    for (const auto& c : b.prior) mode(c.pose.x, c.pose.y, 0, c.p, "#8ecae6");
    if (!after_run || g.scene().bodies[o].held || !g.belief_state().beliefs()[o].uncertain()) continue;
    for (const auto& md : g.belief_state().beliefs()[o].modes)
      mode(md.mean.x(), md.mean.y(), md.sigma, md.w, "#9b5de5");
  }
}
}  // namespace

namespace {
// The drawing's longer side, in pixels; strokes and text are sized in
// pixels too, so a 2 m room and a 40 m house read alike.
constexpr double kPixels = 800;
}  // namespace

DrawResult draw_svg(const ir::Module& m, const GeometricWorld* g, const planner::RunResult* run,
                    const std::string& path) {
  if (!g) return DrawResult::kNoWorld;
  using geometry::Style;
  using geometry::Vec2;
  const geometry::Box2 ws_box = g->scene().layout.workspace.bounds();
  const double side = std::max({ws_box.hi.x() - ws_box.lo.x(), ws_box.hi.y() - ws_box.lo.y(), 1e-3});
  const double margin = 0.04 * side;
  const double ppm = kPixels / (side + 2 * margin);  // pixels per metre
  auto px = [&](double pixels) { return pixels / ppm; };
  geometry::Box2 view{ws_box.lo - Vec2(margin, margin), ws_box.hi + Vec2(margin, margin)};

  // The bodies as drawn: where each truly is (docs/belief.md: not where it
  // is believed), and their labels' places.
  const auto& start = g->scene().initial;
  const auto& now = g->scene().bodies;
  std::vector<size_t> shown;
  std::vector<geometry::Polygon2> shapes;
  for (size_t o = 0; o < now.size(); ++o) {
    if (!start[o].present || now[o].held) continue;
    shown.push_back(o);
    shapes.push_back(geometry::transformed(
        now[o].shape, g->belief_state().belief() ? g->belief_state().truth()[o] : now[o].pose));
  }
  const double font = px(12);
  LabelPlacer placer(view, g->scene().layout.obstacles, shapes, font);
  // Region labels first: the bodies' labels keep clear of them.
  const auto& regions = m.problem.world.regions;
  std::vector<geometry::Polygon2> region_shapes;
  std::vector<Vec2> region_labels;
  for (const auto& r : regions) {
    geometry::Polygon2 p;
    for (const auto& v : r.area.pts) p.pts.emplace_back(v.x, v.y);
    region_labels.push_back(placer.place_region(p, m.name(r.name), px(13)));
    region_shapes.push_back(std::move(p));
  }
  std::vector<PlacedLabel> labels;
  std::vector<std::string> legend;
  for (size_t k = 0; k < shown.size(); ++k) {
    labels.push_back(placer.place(k, m.name(m.problem.objects[shown[k]].name)));
    if (labels.back().where == PlacedLabel::Where::kLegend)
      legend.push_back(std::to_string(labels.back().number) + " " + m.name(m.problem.objects[shown[k]].name));
  }
  // The legend, in columns below the workspace.
  size_t widest = 1;
  for (const auto& l : legend) widest = std::max(widest, l.size());
  const double col = placer.text_box(Vec2(0, 0), widest + 2).hi.x() * 2;
  const size_t cols = std::max<size_t>(1, static_cast<size_t>((view.hi.x() - view.lo.x()) / col));
  const size_t rows = (legend.size() + cols - 1) / cols;
  const double line = 1.5 * font;
  view.lo.y() -= static_cast<double>(rows) * line;

  geometry::Svg svg(view, ppm);
  svg.title(m.name(m.problem.name) + " (" + m.name(m.domain_name) + ")");
  svg.region(g->scene().layout.workspace, Style{"#fafafa", "#222", px(2.4), 1, false});
  static const char* colours[] = {"#ffd166", "#06d6a0", "#118ab2", "#ef476f", "#8338ec", "#fb8500"};
  for (size_t i = 0; i < regions.size(); ++i) {
    svg.polygon(region_shapes[i], Style{colours[i % 6], colours[i % 6], px(1.6), 0.35, false});
    svg.label(region_labels[i], m.name(regions[i].name), px(13), "#333");
  }
  svg.region(g->scene().layout.obstacles, Style{"#555", "#333", px(0.8), 1, false});
  if (run) {
    for (const auto& e : g->executor().executed()) {
      svg.region(g->scene().swept(e.path, e.carried), Style{"#f4a261", "none", 0.0, 0.15, false});
    }
    for (const auto& e : g->executor().executed()) {
      svg.path(e.path, Style{"none", e.carried >= 0 ? "#e76f51" : "#264653", px(2), 0.8, e.carried < 0});
    }
  }
  if (g->belief_state().belief()) draw_belief(m, *g, run != nullptr, px(1), &svg);
  if (run && !g->belief_state().belief()) {
    for (size_t o = 0; o < now.size(); ++o) {
      if (!start[o].present) continue;
      svg.polygon(geometry::transformed(start[o].shape, start[o].pose),
                  Style{"none", "#888", px(1.6), 1, true});
    }
  }
  for (const auto& shape : shapes) svg.polygon(shape, Style{"#8ecae6", "#023047", px(1.6), 1, false});
  for (size_t k = 0; k < shown.size(); ++k) {
    const PlacedLabel& l = labels[k];
    const std::string name = m.name(m.problem.objects[shown[k]].name);
    switch (l.where) {
      case PlacedLabel::Where::kInside: svg.label(l.at, name, font, "#023047"); break;
      case PlacedLabel::Where::kBeside: {
        geometry::Box2 b = placer.text_box(l.at, name.size());
        Vec2 from(std::clamp(l.leader.x(), b.lo.x(), b.hi.x()), std::clamp(l.leader.y(), b.lo.y(), b.hi.y()));
        geometry::Path2 leader;
        leader.poses = {geometry::Pose2{from.x(), from.y(), 0},
                        geometry::Pose2{l.leader.x(), l.leader.y(), 0}};
        svg.path(leader, Style{"none", "#023047", px(0.8), 0.7, false});
        svg.label(l.at, name, font, "#023047");
        break;
      }
      case PlacedLabel::Where::kLegend: {
        // The number, as large as fits the body.
        geometry::Box2 body = geometry::bounds(shapes[k]);
        double fits = 0.8 * std::min(body.hi.x() - body.lo.x(), body.hi.y() - body.lo.y());
        svg.label(l.at, std::to_string(l.number), std::min(font, std::max(fits, px(6))), "#023047");
        break;
      }
    }
  }
  for (size_t i = 0; i < legend.size(); ++i) {
    const size_t row = i / cols, column = i % cols;
    double x = view.lo.x() + col * (static_cast<double>(column) + 0.5);
    double y = ws_box.lo.y() - margin - line * (static_cast<double>(row) + 0.5);
    svg.label(Vec2(x, y), legend[i], font, "#023047");
  }
  const auto& ws = m.problem.world;
  geometry::Polygon2 robot;
  for (const auto& v : ws.robot_shape.pts) robot.pts.emplace_back(v.x, v.y);
  const ir::Pose& h = ws.has_home ? ws.home : ws.robot_pose;
  svg.polygon(geometry::transformed(robot, geometry::Pose2{h.x, h.y, h.theta}),
              Style{"none", "#d62828", px(2.4), 1, false});
  svg.label(Vec2(h.x, h.y), "robot", px(11), "#d62828");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << svg.str();
  return out ? DrawResult::kOk : DrawResult::kCannotWrite;
}

}  // namespace hpn::stdlib
