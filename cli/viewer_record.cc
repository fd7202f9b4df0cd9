// Recording a run for the HTML viewer (see viewer_record.h).
#include "cli/viewer_record.h"

#include <cmath>
#include <set>

#include "planner/run_text.h"
#include "stdlib/geo_world.h"

namespace hpn::cli {

using nlohmann::ordered_json;

namespace {

// Millimetres are enough to draw, and keep the page small.
double mm(double v) { return std::round(v * 1000) / 1000; }
double mrad(double v) { return std::round(v * 10000) / 10000; }

ordered_json points(const geometry::Polygon2& p) {
  ordered_json out = ordered_json::array();
  double lx = NAN, ly = NAN;
  for (const auto& v : p.pts) {
    double x = mm(v.x()), y = mm(v.y());
    if (x == lx && y == ly) continue;
    out.push_back(x);
    out.push_back(y);
    lx = x;
    ly = y;
  }
  return out;
}

geometry::Polygon2 polygon(const ir::Polygon& p) {
  geometry::Polygon2 out;
  for (const auto& v : p.pts) out.pts.emplace_back(v.x, v.y);
  return out;
}

ordered_json pose(const geometry::Pose2& p) { return {mm(p.x), mm(p.y), mrad(p.theta)}; }

// A ring without the points that lie within `tol` of the line through their
// neighbours (swept volumes have many): drawn the same, a fraction of the size.
geometry::Polygon2 simplified(const geometry::Polygon2& p, double tol) {
  const auto& pts = p.pts;
  if (pts.size() <= 3) return p;
  geometry::Polygon2 out;
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto& a = out.pts.empty() ? pts[pts.size() - 1] : out.pts.back();
    const auto& b = pts[i];
    const auto& c = pts[(i + 1) % pts.size()];
    geometry::Vec2 ac = c - a;
    double len = ac.norm();
    double dist = len > 1e-12 ? std::abs(ac.x() * (b - a).y() - ac.y() * (b - a).x()) / len : (b - a).norm();
    bool enough_left = out.pts.size() + (pts.size() - i - 1) >= 3;
    if (dist < tol && enough_left) continue;
    out.pts.push_back(b);
  }
  return out;
}

// A region as rings of points: each component's outer ring, then its holes.
ordered_json rings(const geometry::Region& r, double tol = 0) {
  ordered_json out = ordered_json::array();
  for (const auto& c : r.components()) {
    out.push_back(points(tol > 0 ? simplified(c.outer, tol) : c.outer));
    for (const auto& h : c.holes) out.push_back(points(tol > 0 ? simplified(h, tol) : h));
  }
  return out;
}

// Where body o truly is: in a partially observed world not where it is believed.
const geometry::Pose2& true_pose(const stdlib::GeometricWorld& w, size_t o) {
  return w.belief_state().belief() ? w.belief_state().truth()[o] : w.scene().bodies[o].pose;
}

}  // namespace

// The belief of the bodies uncertain at the start: [[index, [[x, y, sigma,
// weight], ...]], ...], millimetres and thousandths; no modes while held.
ordered_json RunRecorder::belief_now() const {
  ordered_json out = ordered_json::array();
  for (int o : uncertain_) {
    ordered_json modes = ordered_json::array();
    if (!geo_->scene().bodies[static_cast<size_t>(o)].held) {
      for (const auto& m : geo_->belief_state().beliefs()[static_cast<size_t>(o)].modes)
        modes.push_back({mm(m.mean.x()), mm(m.mean.y()), mm(m.sigma), std::lround(m.w * 1000)});
    }
    out.push_back({o, modes});
  }
  return out;
}

RunRecorder::RunRecorder(const planner::Task& task, const stdlib::GeometricWorld* world)
    : task_(task), geo_(world) {
  if (geo_) {
    motions_seen_ = geo_->executor().executed().size();
    for (size_t o = 0; o < geo_->scene().bodies.size(); ++o) {
      const auto& p = true_pose(*geo_, o);
      last_bodies_.push_back({mm(p.x), mm(p.y), mrad(p.theta), geo_->scene().bodies[o].held});
    }
    for (size_t o = 0; geo_->belief_state().belief() && o < geo_->belief_state().beliefs().size(); ++o) {
      if (geo_->belief_state().beliefs()[o].uncertain()) uncertain_.push_back(static_cast<int>(o));
    }
    if (geo_->belief_state().belief()) {
      initial_belief_ = belief_now();
      initial_truth_ = geo_->belief_state().truth();
    }
  }
  initial_ = literals_now();
  last_ = initial_;
}

std::vector<std::string> RunRecorder::literals_now() const {
  std::vector<std::string> out;
  const auto& raw = task_.state.store.raw();
  for (size_t a = 0; a < raw.size(); ++a) {
    planner::ValueId v = raw[a];
    if (v == planner::kNoValue || v == planner::kFalse) continue;
    auto atom = static_cast<planner::AtomId>(a);
    out.push_back(v == planner::kTrue ? task_.print_atom(atom) : task_.print_lit(planner::Lit{atom, v}));
  }
  return out;
}

ordered_json bodies_json(const stdlib::GeometricWorld& world) {
  ordered_json out = ordered_json::array();
  const auto& bodies = world.scene().bodies;
  const ir::Module& m = world.scene().m;
  for (size_t o = 0; o < bodies.size(); ++o) {
    if (!bodies[o].present) continue;
    // Where each body truly is (in a partially observed world, not where it is believed).
    const geometry::Pose2& at =
        world.belief_state().belief() ? world.belief_state().truth()[o] : bodies[o].pose;
    out.push_back({{"name", m.name(m.problem.objects[o].name)},
                   {"x", mm(at.x)},
                   {"y", mm(at.y)},
                   {"theta", mrad(at.theta)},
                   {"held", bodies[o].held}});
  }
  return out;
}

void add_bodies(const stdlib::GeometricWorld& world, ordered_json* doc) {
  (*doc)["bodies"] = bodies_json(world);
}

void RunRecorder::on_step(const planner::ExecutedStep& step) {
  ordered_json f;
  if (geo_) {
    ordered_json motions = ordered_json::array();
    const auto& executed = geo_->executor().executed();
    for (size_t i = motions_seen_; i < executed.size(); ++i) {
      const auto& e = executed[i];
      ordered_json poses = ordered_json::array();
      for (const auto& p : e.path.poses) poses.push_back(pose(p));
      motions.push_back({{"carried", e.carried},
                         {"poses", poses},
                         {"swept", rings(geo_->scene().swept(e.path, e.carried), 0.003)}});
    }
    motions_seen_ = executed.size();
    f["motions"] = motions;
    // The regions the step named (a placement, a room), drawn highlighted.
    ordered_json named = ordered_json::array();
    for (planner::ValueId a : step.args) {
      if (const geometry::Region* r = geo_->scene().region_area(a)) named.push_back(rings(*r));
    }
    f["regions"] = named;
    // The bodies that moved or were picked up or put down: [index, x, y, theta, held].
    ordered_json moved = ordered_json::array();
    const auto& bodies = geo_->scene().bodies;
    for (size_t o = 0; o < bodies.size(); ++o) {
      const auto& p = true_pose(*geo_, o);
      ordered_json now = {mm(p.x), mm(p.y), mrad(p.theta), bodies[o].held};
      if (o < last_bodies_.size() && last_bodies_[o] == now) continue;
      moved.push_back({o, now[0], now[1], now[2], now[3]});
      if (o >= last_bodies_.size()) last_bodies_.resize(o + 1);
      last_bodies_[o] = std::move(now);
    }
    f["moved"] = moved;
    // Whatever its name, a step that put a body down (the world's record of it).
    bool placed = step.ok && !geo_->executor().done().empty() && geo_->executor().done().back().put_down >= 0;
    if (placed && geo_->executor().last_slip() > 1e-9) f["slip"] = mm(geo_->executor().last_slip());
    if (geo_->belief_state().belief()) f["belief"] = belief_now();
  }
  std::vector<std::string> now = literals_now();
  std::set<std::string> before(last_.begin(), last_.end()), after(now.begin(), now.end());
  ordered_json added = ordered_json::array(), removed = ordered_json::array();
  for (const auto& l : now)
    if (!before.count(l)) added.push_back(l);
  for (const auto& l : last_)
    if (!after.count(l)) removed.push_back(l);
  f["added"] = added;
  f["removed"] = removed;
  last_ = std::move(now);
  frames_.push_back(std::move(f));
}

ordered_json RunRecorder::scene() const {
  if (!geo_) return nullptr;
  const ir::Module& m = geo_->scene().m;
  const ir::WorldSpec& ws = m.problem.world;
  ordered_json s;
  s["workspace"] = rings(geo_->scene().layout.workspace);
  s["obstacles"] = rings(geo_->scene().layout.obstacles);
  ordered_json regions = ordered_json::array();
  for (const auto& r : ws.regions)
    regions.push_back({{"name", m.name(r.name)}, {"points", points(polygon(r.area))}});
  s["regions"] = regions;
  ordered_json bodies = ordered_json::array();
  const auto& start = geo_->scene().initial;
  for (size_t o = 0; o < start.size(); ++o) {
    const auto& b = start[o];
    // The body's pose in the robot's frame while it is carried: the inverse of its grip.
    geometry::Pose2 carry = geometry::relative(b.grip, geometry::Pose2{});
    bodies.push_back({{"name", m.name(m.problem.objects[o].name)},
                      {"present", b.present},
                      {"shape", points(b.shape)},
                      {"pose", pose(geo_->belief_state().belief() ? initial_truth_[o] : b.pose)},
                      {"held", b.held},
                      {"carry", pose(carry)}});
  }
  s["bodies"] = bodies;
  if (geo_->belief_state().belief()) s["belief"] = initial_belief_;
  const ir::Pose& h = ws.has_home ? ws.home : ws.robot_pose;
  s["robot"] = {{"shape", points(polygon(ws.robot_shape))},
                {"home", pose(geometry::Pose2{h.x, h.y, h.theta})}};
  return s;
}

}  // namespace hpn::cli
