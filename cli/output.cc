// Text, JSON, DOT and IPC renderings of a run, and the geometry of its
// executed steps in a geometric world.
#include "cli/output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "planner/run_text.h"
#include "stdlib/geo_world.h"

namespace hpn::cli {

using planner::PeepholeResult;
using planner::RunResult;
using planner::Task;
using planner::TreeNode;

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

namespace {

std::string join(const std::vector<std::string>& xs) {
  std::string s;
  for (size_t i = 0; i < xs.size(); ++i) s += (i ? ", " : "") + xs[i];
  return s;
}

// A plan step as the tree shows it: abstract ones marked.
std::vector<std::string> plan_text(const Task& task, const TreeNode& n) {
  std::vector<std::string> out;
  out.reserve(n.plan.size());
  for (const auto& st : n.plan)
    out.push_back(planner::planned_call(task, st) + (st.abstract ? " [abstract]" : ""));
  return out;
}

const char* peephole_name(PeepholeResult p) { return p == PeepholeResult::kAdopted ? "adopted" : "none"; }

void tree_text(const Task& task, const TreeNode& n, int depth, std::string* out) {
  std::string pad(static_cast<size_t>(depth) * 2, ' ');
  *out += pad + "goal {" + join(planner::lits_text(task, n.goal)) + "}";
  if (!n.levels.empty()) {
    *out += " levels {";
    for (size_t i = 0; i < n.levels.size(); ++i) {
      *out += (i ? ", " : "") + planner::op_name(task, n.levels[i].first) + ": " +
              std::to_string(n.levels[i].second);
    }
    *out += "}";
  }
  *out += std::string(" -> ") + planner::node_outcome_name(n.outcome);
  if (n.plans > 1) *out += " after " + std::to_string(n.plans) + " plans";
  if (n.peephole != PeepholeResult::kNotTried) {
    *out += " [peephole: " +
            std::string(n.peephole == PeepholeResult::kAdopted ? "flat plan adopted" : "no flat plan") +
            ", " + std::to_string(n.peephole_expansions) + " expansions]";
  }
  *out += "\n";
  std::vector<std::string> plan = plan_text(task, n);
  for (size_t i = 0; i < plan.size(); ++i) *out += pad + "  " + std::to_string(i + 1) + ") " + plan[i] + "\n";
  for (const auto& c : n.children) tree_text(task, c, depth + 1, out);
}

nlohmann::ordered_json tree_json(const Task& task, const TreeNode& n) {
  nlohmann::ordered_json j;
  j["goal"] = planner::lits_text(task, n.goal);
  nlohmann::ordered_json levels = nlohmann::ordered_json::object();
  for (const auto& [op, l] : n.levels) levels[planner::op_name(task, op)] = l;
  j["levels"] = levels;
  j["plan"] = plan_text(task, n);
  j["plans"] = n.plans;
  j["outcome"] = planner::node_outcome_name(n.outcome);
  if (n.peephole != PeepholeResult::kNotTried)
    j["peephole"] = {{"result", peephole_name(n.peephole)}, {"expansions", n.peephole_expansions}};
  nlohmann::ordered_json kids = nlohmann::ordered_json::array();
  for (const auto& c : n.children) kids.push_back(tree_json(task, c));
  j["children"] = kids;
  return j;
}

}  // namespace

std::string text_output(const RunResult& r, const Task& task, bool tree) {
  std::string out;
  if (tree) {
    tree_text(task, r.tree, 0, &out);
    if (r.peephole_enabled) {
      const auto& ps = r.stats.peephole;
      out += "peephole: plans=" + std::to_string(ps.plans) + " adopted=" + std::to_string(ps.adopted) +
             " expansions=" + std::to_string(ps.expansions) + "\n";
    }
  }
  int n = 1;
  for (const auto& s : r.steps) {
    out += std::to_string(n++) + ". " + planner::step_call(task, s) + (s.ok ? "" : " [failed]") + "\n";
  }
  return out + summary_line(r.status, r.stats);
}

std::string summary_line(planner::Outcome status, const planner::RunStats& st) {
  std::string out = std::string(planner::outcome_name(status)) + ": problems=" + std::to_string(st.problems) +
                    " longest=" + std::to_string(st.longest) + " steps=" + std::to_string(st.steps) +
                    " replans=" + std::to_string(st.replans) +
                    " expansions=" + std::to_string(st.expansions) + " seconds=" + format_seconds(st.seconds);
  if (st.peak_memory_mb >= 0) out += " peak_memory_mb=" + std::to_string(std::lround(st.peak_memory_mb));
  return out + "\n";
}

nlohmann::ordered_json stats_json(const planner::RunStats& st) {
  nlohmann::ordered_json j = {{"problems", st.problems},     {"longest", st.longest},
                              {"steps", st.steps},           {"replans", st.replans},
                              {"expansions", st.expansions}, {"seconds", st.seconds}};
  if (st.peak_memory_mb >= 0) j["peak_memory_mb"] = std::round(st.peak_memory_mb * 10) / 10;
  return j;
}

nlohmann::ordered_json json_output(const RunResult& r, const Task& task, bool tree) {
  const ir::Module& m = task.module;
  nlohmann::ordered_json j;
  j["status"] = planner::outcome_name(r.status);
  j["domain"] = m.name(m.domain_name);
  j["problem"] = m.name(m.problem.name);
  nlohmann::ordered_json plan = nlohmann::ordered_json::array();
  int n = 1;
  for (const auto& s : r.steps) {
    plan.push_back({{"step", n++},
                    {"prim", planner::prim_name(task, s)},
                    {"args", planner::step_args(task, s)},
                    {"operator", planner::op_name(task, s.op)},
                    {"depth", s.depth},
                    {"ok", s.ok}});
    if (!s.seen.empty()) {
      // What a look saw (docs/belief.md), in any world that reports it.
      nlohmann::ordered_json seen = nlohmann::ordered_json::array();
      for (const auto& d : s.seen)
        seen.push_back(
            {{"body", d.body}, {"at", {std::round(d.x * 1e6) / 1e6, std::round(d.y * 1e6) / 1e6}}});
      plan.back()["detections"] = seen;
    }
  }
  if (r.believed >= 0) j["believed"] = std::round(r.believed * 1e6) / 1e6;
  j["plan"] = plan;
  const auto& st = r.stats;
  j["stats"] = stats_json(st);
  j["final"] = {{"holds", r.final_holds}, {"literals", planner::lits_text(task, r.final_literals)}};
  if (r.peephole_enabled) {
    // Beside "stats", whose keys docs/cli.md fixes: the peephole's share of them.
    j["peephole"] = {{"plans", st.peephole.plans},
                     {"adopted", st.peephole.adopted},
                     {"expansions", st.peephole.expansions},
                     {"seconds", st.peephole.seconds}};
  }
  if (r.status != planner::Outcome::kSolved) j["explanation"] = r.explanation;
  if (tree) j["tree"] = tree_json(task, r.tree);
  return j;
}

namespace {

// Poses and points at full precision: the checker replays them exactly.
nlohmann::ordered_json pose_json(const geometry::Pose2& p) { return {p.x, p.y, p.theta}; }

nlohmann::ordered_json ring_json(const geometry::Polygon2& p) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& v : p.pts) out.push_back({v.x(), v.y()});
  return out;
}

// The step's region arguments that the problem does not name: a footprint
// as its body and pose, any other as its polygons.
nlohmann::ordered_json made_regions(const stdlib::GeometricWorld& world, const Task& task,
                                    const planner::ExecutedStep& s) {
  const ir::Module& m = task.module;
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (size_t i = 0; i < s.args.size(); ++i) {
    planner::ValueId v = s.args[i];
    const geometry::Region* area = world.scene().region_area(v);
    if (!area ||
        std::find(task.region_values.begin(), task.region_values.end(), v) != task.region_values.end())
      continue;
    nlohmann::ordered_json r = {{"arg", i}, {"value", task.print(v)}};
    int body = -1;
    geometry::Pose2 pose;
    if (world.scene().footprint_of(v, &body, &pose)) {
      r["footprint"] = m.name(m.problem.objects[static_cast<size_t>(body)].name);
      r["pose"] = pose_json(pose);
    } else {
      nlohmann::ordered_json polys = nlohmann::ordered_json::array();
      for (const auto& c : area->components()) {
        nlohmann::ordered_json holes = nlohmann::ordered_json::array();
        for (const auto& h : c.holes) holes.push_back(ring_json(h));
        polys.push_back({{"outer", ring_json(c.outer)}, {"holes", holes}});
      }
      r["polygons"] = polys;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

void add_geometry(const stdlib::GeometricWorld& world, const RunResult& r, const Task& task,
                  nlohmann::ordered_json* doc) {
  const ir::Module& m = task.module;
  auto body_name = [&](int o) -> nlohmann::ordered_json {
    if (o < 0) return nullptr;
    return m.name(m.problem.objects[static_cast<size_t>(o)].name);
  };
  const auto& done = world.executor().done();
  const auto& executed = world.executor().executed();
  size_t ok =
      static_cast<size_t>(std::count_if(r.steps.begin(), r.steps.end(), [](const auto& s) { return s.ok; }));
  if (ok != done.size()) return;  // a world wrapped by another: its record is not the run's
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  size_t k = 0;
  for (size_t n = 0; n < r.steps.size(); ++n) {
    const planner::ExecutedStep& s = r.steps[n];
    if (!s.ok) continue;
    const auto& d = done[k++];
    nlohmann::ordered_json motions = nlohmann::ordered_json::array();
    for (size_t i = d.first_motion; i < d.first_motion + d.motions; ++i) {
      nlohmann::ordered_json poses = nlohmann::ordered_json::array();
      for (const auto& p : executed[i].path.poses) poses.push_back(pose_json(p));
      motions.push_back({{"carried", body_name(executed[i].carried)}, {"poses", poses}});
    }
    nlohmann::ordered_json g = {
        {"step", n + 1}, {"motions", motions}, {"regions", made_regions(world, task, s)}};
    if (d.put_down >= 0) g["put_down"] = {{"body", body_name(d.put_down)}, {"pose", pose_json(d.rest)}};
    steps.push_back(g);
  }
  (*doc)["geometry"] = {{"steps", steps}};
}

std::string tree_dot(const TreeNode& root, const Task& task) {
  std::string out = "digraph hpn {\n  node [shape=box, fontname=\"monospace\", fontsize=10];\n";
  int next = 0;
  auto esc = [](const std::string& s) {
    std::string o;
    for (char c : s) {
      if (c == '"' || c == '\\') o += '\\';
      o += c;
    }
    return o;
  };
  std::function<int(const TreeNode&)> visit = [&](const TreeNode& n) {
    int id = next++;
    out += "  n" + std::to_string(id) + " [label=\"" +
           esc("{" + join(planner::lits_text(task, n.goal)) + "}") + "\\n" +
           planner::node_outcome_name(n.outcome);
    if (n.peephole != PeepholeResult::kNotTried) {
      out += n.peephole == PeepholeResult::kAdopted ? " (peephole: flat plan adopted)"
                                                    : " (peephole: no flat plan)";
    }
    std::vector<std::string> plan = plan_text(task, n);
    for (size_t i = 0; i < plan.size(); ++i) out += "\\l" + std::to_string(i + 1) + ") " + esc(plan[i]);
    out += "\\l\"];\n";
    for (const auto& c : n.children) {
      int cid = visit(c);
      out += "  n" + std::to_string(id) + " -> n" + std::to_string(cid) + ";\n";
    }
    return id;
  };
  visit(root);
  return out + "}\n";
}

std::string ipc_plan(const RunResult& r, const Task& task) {
  std::string out;
  for (const auto& s : r.steps) {
    if (!s.ok) continue;
    out += "(" + planner::prim_name(task, s);
    for (const auto& a : planner::step_args(task, s)) out += " " + a;
    out += ")\n";
  }
  return out;
}

}  // namespace hpn::cli
