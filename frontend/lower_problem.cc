// Lowering of a problem: its world geometry (with the checks that need no
// geometry library), init and goal, and the problem-wide checks: stored
// fluents that must be initialised (those with atoms: every parameter type
// has a value in the problem), init set twice, inconsistent goals.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "frontend/conflict_match.h"
#include "frontend/lower_internal.h"
#include "ir/dump.h"

namespace hpn::frontend {

using ir::TypeKind;

namespace {

constexpr double kMaxCoordinate = 1e6;  // metres: beyond this geometry loses precision
// Metres: a side shorter than this is below the geometry's tolerances (its
// containment tests grow regions by 1e-6), where a body would be "in" a
// region it stands beside.
constexpr double kMinExtent = 1e-5;

double cross(ir::Point o, ir::Point a, ir::Point b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool segments_cross(ir::Point a, ir::Point b, ir::Point c, ir::Point d) {
  double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on = [](ir::Point p, ir::Point q, ir::Point r) {
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return (d1 == 0 && on(c, d, a)) || (d2 == 0 && on(c, d, b)) || (d3 == 0 && on(a, b, c)) ||
         (d4 == 0 && on(a, b, d));
}

// A literal's identity for problem-wide checks: fluent and printed arguments.
std::string atom_key(const ir::Module& m, const ir::Literal& l) {
  std::string k = std::to_string(l.fluent.index()) + "(";
  for (const auto& a : l.args) k += ir::expr_to_string(m, a, nullptr) + ",";
  return k + ")";
}

}  // namespace

void Lowerer::check_polygon(const ir::Polygon& p, ir::SourceLoc loc, const std::string& what) {
  size_t n = p.pts.size();
  for (const auto& v : p.pts) {
    if (!(std::fabs(v.x) <= kMaxCoordinate) || !(std::fabs(v.y) <= kMaxCoordinate)) {
      diags_.report(DiagKind::BadGeometry, loc, {what + " has a coordinate beyond 1e6 m"});
      return;
    }
  }
  if (n < 3) {
    diags_.report(DiagKind::BadGeometry, loc,
                  {what + " needs at least 3 points, found " + std::to_string(n)});
    return;
  }
  double area = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto& a = p.pts[i];
    const auto& b = p.pts[(i + 1) % n];
    area += a.x * b.y - b.x * a.y;
  }
  if (std::fabs(area) < 2 * kMinExtent * kMinExtent) {
    diags_.report(
        DiagKind::BadGeometry, loc,
        {what + (area == 0 ? " has zero area" : " has next to no area (under 1e-10 square metres)")});
    return;
  }
  if (n > 2000) return;  // too large to check pairwise here; the geometry layer re-checks
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex
      if (segments_cross(p.pts[i], p.pts[(i + 1) % n], p.pts[j], p.pts[(j + 1) % n])) {
        diags_.report(DiagKind::BadGeometry, loc,
                      {what + " is not simple: edges " + std::to_string(i + 1) + " and " +
                       std::to_string(j + 1) + " cross"});
        return;
      }
    }
  }
}

// rect/polygon areas in world coordinates; box/polygon shapes around the origin.
ir::Polygon Lowerer::lower_area(const ast::ShapeExpr& s) {
  ir::Polygon p;
  p.loc = s.loc;
  // A number the lexer already rejected (1e999) stands as 0: judging the
  // shape it belongs to would add a second, misleading error.
  bool rejected =
      std::any_of(s.nums.begin(), s.nums.end(), [](const ast::Number& n) { return n.out_of_range; });
  for (const auto& pt : s.points) rejected = rejected || pt.x.out_of_range || pt.y.out_of_range;
  if (rejected) {
    p.pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    return p;
  }
  if (s.kind == ast::ShapeExpr::kPolygon) {
    for (const auto& pt : s.points) p.pts.push_back({pt.x.value, pt.y.value});
    check_polygon(p, s.loc, "polygon");
    return p;
  }
  double x0, y0, x1, y1;
  if (s.kind == ast::ShapeExpr::kBox) {
    double w = s.nums[0].value, h = s.nums[1].value;
    if (!(w > 0) || !(h > 0)) {
      diags_.report(DiagKind::BadGeometry, s.loc, {"box needs a positive width and height"});
    } else if (w > kMaxCoordinate || h > kMaxCoordinate) {
      diags_.report(DiagKind::BadGeometry, s.loc, {"box is larger than 1e6 m"});
      w = h = 1;
    } else if (w < kMinExtent || h < kMinExtent) {
      diags_.report(DiagKind::BadGeometry, s.loc,
                    {"box is smaller than 0.01 mm across: width and height need at least 1e-5 m"});
      w = h = 1;
    }
    x0 = -w / 2, y0 = -h / 2, x1 = w / 2, y1 = h / 2;
  } else {
    x0 = s.nums[0].value, y0 = s.nums[1].value, x1 = s.nums[2].value, y1 = s.nums[3].value;
    for (double v : {x0, y0, x1, y1}) {
      if (!(std::fabs(v) <= kMaxCoordinate)) {
        diags_.report(DiagKind::BadGeometry, s.loc, {"rect has a coordinate beyond 1e6 m"});
        x0 = y0 = 0, x1 = y1 = 1;
        break;
      }
    }
    if (!(x1 > x0) || !(y1 > y0)) {
      diags_.report(DiagKind::BadGeometry, s.loc, {"rect(x0, y0, x1, y1) needs x0 < x1 and y0 < y1"});
    } else if (x1 - x0 < kMinExtent || y1 - y0 < kMinExtent) {
      diags_.report(DiagKind::BadGeometry, s.loc,
                    {"rect is narrower than 0.01 mm: its sides need at least 1e-5 m"});
    }
  }
  p.pts = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return p;
}

void Lowerer::lower_world() {
  const ast::Problem& p = *in_.problem;
  ir::WorldSpec& w = m_.problem.world;
  w.present = p.has_world;
  w.loc = p.world_loc;
  std::map<uint32_t, ir::SourceLoc> bodies;
  bool sensor = false, tolerance = false, confidence = false;
  auto pose = [&](const ast::PoseExpr& e) {
    for (double v : {e.x.value, e.y.value, e.theta.value}) {
      if (!(std::fabs(v) <= kMaxCoordinate)) {
        diags_.report(DiagKind::BadGeometry, e.loc, {"pose has a coordinate beyond 1e6"});
        return ir::Pose{};
      }
    }
    return ir::Pose{e.x.value, e.y.value, e.theta.value};
  };
  auto once = [&](bool* flag, const ast::WorldItem& item, const char* what) {
    if (*flag) {
      diags_.report(DiagKind::DuplicateWorld, item.loc,
                    {std::string("the world has more than one '") + what + "'"});
      return false;
    }
    *flag = true;
    return true;
  };
  for (const auto& item : p.world) {
    switch (item.kind) {
      case ast::WorldItem::kWorkspace:
        if (once(&w.has_workspace, item, "workspace")) w.workspace = lower_area(item.shape);
        break;
      case ast::WorldItem::kRobot:
        if (once(&w.has_robot, item, "robot")) {
          w.robot_shape = lower_area(item.shape);
          w.robot_pose = pose(item.pose);
          if (!w.has_home) w.home_loc = item.loc;
        }
        break;
      case ast::WorldItem::kHome:
        if (once(&w.has_home, item, "home")) {
          w.home = pose(item.pose);
          w.home_loc = item.loc;
        }
        break;
      case ast::WorldItem::kRegion: break;  // collected with the problem's names
      case ast::WorldItem::kObstacle: w.obstacles.push_back(lower_area(item.shape)); break;
      case ast::WorldItem::kBody: {
        const GlobalName* g = global(item.name);
        if (!g || g->kind != GlobalName::kObject) {
          diags_.report(DiagKind::UnknownObject, item.name_loc,
                        {item.name, did_you_mean(item.name, names_of(GlobalName::kObject))});
          break;
        }
        if (bodies.count(g->index)) {
          diags_.report(DiagKind::DuplicateWorld, item.loc,
                        {"object '" + item.name + "' has more than one body"});
          break;
        }
        bodies[g->index] = item.loc;
        ir::Body b{ir::ObjectId(g->index), lower_area(item.shape), pose(item.pose), 0, {}, item.loc};
        lower_uncertainty(item, pose, &b);
        w.bodies.push_back(std::move(b));
        break;
      }
      case ast::WorldItem::kSensor:
        if (once(&sensor, item, "sensor")) lower_settings(item, &w.belief);
        break;
      case ast::WorldItem::kGraspTolerance:
        if (once(&tolerance, item, "grasp tolerance")) lower_settings(item, &w.belief);
        break;
      case ast::WorldItem::kConfidence:
        if (once(&confidence, item, "confidence")) lower_settings(item, &w.belief);
        break;
    }
  }
  if (w.has_robot && !w.has_home) w.home = w.robot_pose;
}

// A body's `sigma S` or discrete prior (BELIEF.md section 1): a negative or
// non-finite sigma, a probability outside [0, 1], or a prior that does not
// sum to 1 within 1e-6 is reported where it is written.
void Lowerer::lower_uncertainty(const ast::WorldItem& item,
                                const std::function<ir::Pose(const ast::PoseExpr&)>& pose, ir::Body* b) {
  if (item.has_sigma) {
    double s = item.sigma.value;
    if (!std::isfinite(s) || s < 0) {
      diags_.report(DiagKind::BadBelief, item.sigma.loc,
                    {"sigma must be a finite, non-negative number of metres"});
    } else if (s > kMaxCoordinate) {
      diags_.report(DiagKind::BadBelief, item.sigma.loc, {"sigma is larger than 1e6 m"});
    } else {
      b->sigma = s;
    }
  }
  if (item.prior.empty()) return;
  double sum = 0;
  bool ok = true;
  for (const auto& c : item.prior) {
    double p = c.p.value;
    if (!std::isfinite(p) || p < 0 || p > 1) {
      diags_.report(DiagKind::BadBelief, c.p.loc, {"a prior probability must lie in [0, 1]"});
      ok = false;
      continue;
    }
    sum += p;
    b->prior.push_back(ir::PriorPose{pose(c.pose), p, c.pose.loc});
  }
  if (ok && std::fabs(sum - 1) > 1e-6) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", sum);
    diags_.report(DiagKind::BadBelief, item.prior_loc,
                  {std::string("the prior's probabilities sum to ") + buf + ", not 1"});
    ok = false;
  }
  if (!ok) b->prior.clear();
  if (!b->prior.empty()) b->pose = b->prior.front().pose;
}

// `sensor range R noise N miss M`, `grasp tolerance T`, `confidence C`.
void Lowerer::lower_settings(const ast::WorldItem& item, ir::BeliefSpec* spec) {
  for (const auto& [key, n] : item.settings) {
    double v = n.value;
    bool finite = std::isfinite(v);
    if (key == "miss") {
      if (!finite || v < 0 || v >= 1)
        diags_.report(DiagKind::BadBelief, n.loc, {"the sensor's miss probability must lie in [0, 1)"});
      else
        spec->miss = v;
    } else if (key == "confidence") {
      if (!finite || v <= 0 || v > 1)
        diags_.report(DiagKind::BadBelief, n.loc, {"confidence must lie in (0, 1]"});
      else
        spec->confidence = v;
    } else {
      const char* what = key == "range"   ? "the sensor's range"
                         : key == "noise" ? "the sensor's noise"
                                          : "the grasp tolerance";
      if (!finite || v < 0 || v > kMaxCoordinate) {
        diags_.report(DiagKind::BadBelief, n.loc,
                      {std::string(what) + " must be a finite, non-negative number of metres (at most 1e6)"});
      } else if (key == "range") {
        spec->range = v;
      } else if (key == "noise") {
        spec->noise = v;
      } else {
        spec->grasp_tolerance = v;
      }
    }
  }
}

void Lowerer::lower_problem() {
  const ast::Problem& p = *in_.problem;
  m_.problem.present = true;
  m_.problem.name = m_.symbols.intern(p.name);
  m_.problem.domain = m_.symbols.intern(p.domain);
  m_.problem.loc = p.name_loc;
  lower_world();
  std::vector<ir::Slot> none;
  Scope s;
  s.mode = Scope::kProblem;
  s.slots = &none;
  // A literal with an error (an unknown name, a wrong argument) is reported
  // where it is and left out of init or goal, so the problem-wide checks do
  // not report what follows from it. The fluent it names still counts as set
  // by init; when that name is unknown, what init sets is not known.
  std::set<uint32_t> named_in_init;
  bool init_names_unknown = false;
  for (const auto& l : p.init) {
    if (out_of_time("compiling the problem's init", true)) return;
    const GlobalName* g = global(l.fluent);
    if (g && g->kind == GlobalName::kFluent)
      named_in_init.insert(g->index);
    else
      init_names_unknown = true;
    int before = diags_.error_count();
    ir::Literal lit = lower_literal(l, s);
    if (lit.fluent.valid() && m_.fluent(lit.fluent).computed) {
      diags_.report(DiagKind::ComputedInInit, l.fluent_loc, {l.fluent});
      continue;
    }
    if (lit.fluent.valid() && diags_.error_count() == before) m_.problem.init.push_back(std::move(lit));
  }
  for (const auto& l : p.goal) {
    int before = diags_.error_count();
    ir::Literal lit = lower_literal(l, s);
    if (lit.fluent.valid() && diags_.error_count() == before) m_.problem.goal.push_back(std::move(lit));
  }
  for (const auto& a : p.axioms) {
    if (out_of_time("compiling the derived predicates' rules", true)) return;
    ir::Axiom out;
    out.head = lower_literal(a.head, s);
    for (const auto& l : a.body) out.body.push_back(lower_literal(l, s));
    out.stratum = a.stratum;
    m_.problem.axioms.push_back(std::move(out));
  }
  if (out_of_time("compiling the problem")) return;
  check_initialisation(named_in_init, init_names_unknown);
  // A PDDL goal at odds with itself or with an invariant the translation
  // found is a problem without a plan (the planner says so, exit 3), not an
  // error in the input.
  if (in_.builtins) check_goal_consistency();
}

// Does the problem have a value of this parameter type? Not when it is an
// entity type without objects (of it or a subtype) or a region and the
// problem names none: a fluent over it has no atom for init to set.
bool Lowerer::has_values(ir::TypeRef t) const {
  const auto& n = m_.types.node(t);
  if (n.kind == TypeKind::kRegion) return !m_.problem.world.regions.empty();
  if (n.kind != TypeKind::kEntity) return true;
  for (const auto& o : m_.problem.objects) {
    if (o.type.valid() && th_.is_subtype(o.type, n.entity)) return true;
  }
  return false;
}

void Lowerer::check_initialisation(const std::set<uint32_t>& named_in_init, bool init_names_unknown) {
  std::map<std::string, const ir::Literal*> seen;
  for (const auto& l : m_.problem.init) {
    if (out_of_time("checking the problem's init", true)) return;
    std::string key = atom_key(m_, l);
    auto [it, inserted] = seen.emplace(key, &l);
    if (!inserted) {
      std::string a = ir::expr_to_string(m_, it->second->value, nullptr);
      std::string b = ir::expr_to_string(m_, l.value, nullptr);
      if (a != b) {
        std::string atom = ir::literal_to_string(m_, l, nullptr);
        atom = atom.substr(0, atom.rfind(" = "));
        diags_.report(DiagKind::ConflictingInit, l.loc, {atom, a, b});
      }
    }
  }
  if (init_names_unknown) return;
  for (size_t i = 0; i < m_.fluents.size(); ++i) {
    const auto& f = m_.fluents[i];
    if (f.computed || m_.types.kind(f.value) == TypeKind::kBool || named_in_init.count(i)) continue;
    // A PDDL function (`T?`) is `nothing` where the problem gives no value.
    if (!in_.builtins && m_.types.kind(f.value) == TypeKind::kOptional) continue;
    // A type in error is reported where it is written.
    bool known = !mentions_unknown(f.value);
    bool has_atoms = true;
    for (const auto& p : f.params) {
      known = known && !mentions_unknown(p.type);
      has_atoms = has_atoms && has_values(p.type);
    }
    if (!known || !has_atoms) continue;
    diags_.report(DiagKind::Uninitialised, m_.problem.loc, {m_.name(f.name), tname(f.value)});
  }
}

void Lowerer::check_goal_consistency() {
  const auto& goal = m_.problem.goal;
  std::map<std::string, size_t> seen;
  for (size_t i = 0; i < goal.size(); ++i) {
    auto [it, inserted] = seen.emplace(atom_key(m_, goal[i]), i);
    if (inserted) continue;
    std::string a = ir::literal_to_string(m_, goal[it->second], nullptr);
    std::string b = ir::literal_to_string(m_, goal[i], nullptr);
    if (ir::expr_to_string(m_, goal[it->second].value, nullptr) !=
        ir::expr_to_string(m_, goal[i].value, nullptr)) {
      diags_.report(DiagKind::InconsistentGoal, goal[i].loc,
                    {a.append(" and ").append(b).append(" cannot both hold")});
    }
  }
  // Domain conflicts without a `when` are decided here; conditional ones by the planner.
  for (const auto& c : m_.conflicts) {
    if (c.has_when || goal.size() > 200) continue;
    bool valid = true;
    for (const auto& l : c.lits) valid = valid && l.fluent.valid();
    if (!valid) continue;
    std::vector<const ir::Literal*> lits;
    lits.reserve(goal.size());
    for (const auto& g : goal) lits.push_back(&g);
    std::vector<size_t> used;
    if (conflict_matches(m_, c, lits, nullptr, &used)) {
      std::string matched;
      for (size_t k = 0; k < used.size(); ++k) {
        matched += (k ? " and " : "") + ir::literal_to_string(m_, goal[used[k]], nullptr);
      }
      diags_.report(DiagKind::InconsistentGoal, goal[used.back()].loc,
                    {matched + " match the conflict declared at line " + std::to_string(line_of(c.loc))});
    }
  }
}

bool lower(const LowerInput& in, DiagEngine& diags, ir::Module* out) {
  Lowerer l(in, diags, *out);
  return l.run();
}

}  // namespace hpn::frontend
