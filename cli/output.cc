// Text, JSON, DOT and IPC renderings of a run.
#include "cli/output.h"

#include <cmath>
#include <cstdio>
#include <functional>

#include "planner/run_text.h"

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
  const auto& st = r.stats;
  out += std::string(planner::outcome_name(r.status)) + ": problems=" + std::to_string(st.problems) +
         " longest=" + std::to_string(st.longest) + " steps=" + std::to_string(st.steps) +
         " replans=" + std::to_string(st.replans) + " expansions=" + std::to_string(st.expansions) +
         " seconds=" + format_seconds(st.seconds);
  if (st.peak_memory_mb >= 0) out += " peak_memory_mb=" + std::to_string(std::lround(st.peak_memory_mb));
  return out + "\n";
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
  }
  j["plan"] = plan;
  const auto& st = r.stats;
  j["stats"] = {{"problems", st.problems}, {"longest", st.longest},       {"steps", st.steps},
                {"replans", st.replans},   {"expansions", st.expansions}, {"seconds", st.seconds}};
  if (st.peak_memory_mb >= 0) j["stats"]["peak_memory_mb"] = std::round(st.peak_memory_mb * 10) / 10;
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
