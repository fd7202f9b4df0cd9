// Text, JSON, DOT and IPC renderings of a run.
#include "cli/output.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace hpn::cli {

using planner::RunResult;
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

void tree_text(const TreeNode& n, int depth, std::string* out) {
  std::string pad(static_cast<size_t>(depth) * 2, ' ');
  *out += pad + "goal {" + join(n.goal) + "}";
  if (!n.levels.empty()) {
    *out += " levels {";
    for (size_t i = 0; i < n.levels.size(); ++i) {
      *out += (i ? ", " : "") + n.levels[i].first + ": " + std::to_string(n.levels[i].second);
    }
    *out += "}";
  }
  *out += " -> " + n.outcome;
  if (n.plans > 1) *out += " after " + std::to_string(n.plans) + " plans";
  if (!n.peephole.empty()) {
    *out += " [peephole: " + std::string(n.peephole == "adopted" ? "flat plan adopted" : "no flat plan") +
            ", " + std::to_string(n.peephole_expansions) + " expansions]";
  }
  *out += "\n";
  for (size_t i = 0; i < n.plan.size(); ++i) {
    *out += pad + "  " + std::to_string(i + 1) + ") " + n.plan[i] + "\n";
  }
  for (const auto& c : n.children) tree_text(c, depth + 1, out);
}

nlohmann::ordered_json tree_json(const TreeNode& n) {
  nlohmann::ordered_json j;
  j["goal"] = n.goal;
  nlohmann::ordered_json levels = nlohmann::ordered_json::object();
  for (const auto& [name, l] : n.levels) levels[name] = l;
  j["levels"] = levels;
  j["plan"] = n.plan;
  j["plans"] = n.plans;
  j["outcome"] = n.outcome;
  if (!n.peephole.empty()) j["peephole"] = {{"result", n.peephole}, {"expansions", n.peephole_expansions}};
  nlohmann::ordered_json kids = nlohmann::ordered_json::array();
  for (const auto& c : n.children) kids.push_back(tree_json(c));
  j["children"] = kids;
  return j;
}

}  // namespace

std::string text_output(const RunResult& r, bool tree) {
  std::string out;
  if (tree) {
    tree_text(r.tree, 0, &out);
    if (r.peephole_enabled) {
      const auto& ps = r.stats.peephole;
      out += "peephole: plans=" + std::to_string(ps.plans) + " adopted=" + std::to_string(ps.adopted) +
             " expansions=" + std::to_string(ps.expansions) + "\n";
    }
  }
  int n = 1;
  for (const auto& s : r.steps) {
    out += std::to_string(n++) + ". " + s.prim + "(" + join(s.args) + ")" + (s.ok ? "" : " [failed]") + "\n";
  }
  const auto& st = r.stats;
  out += std::string(planner::outcome_name(r.status)) + ": problems=" + std::to_string(st.problems) +
         " longest=" + std::to_string(st.longest) + " steps=" + std::to_string(st.steps) +
         " replans=" + std::to_string(st.replans) + " expansions=" + std::to_string(st.expansions) +
         " seconds=" + format_seconds(st.seconds);
  if (st.peak_memory_mb >= 0) out += " peak_memory_mb=" + std::to_string(std::lround(st.peak_memory_mb));
  return out + "\n";
}

nlohmann::ordered_json json_output(const RunResult& r, const std::string& domain, const std::string& problem,
                                   bool tree) {
  nlohmann::ordered_json j;
  j["status"] = planner::outcome_name(r.status);
  j["domain"] = domain;
  j["problem"] = problem;
  nlohmann::ordered_json plan = nlohmann::ordered_json::array();
  int n = 1;
  for (const auto& s : r.steps) {
    plan.push_back({{"step", n++},
                    {"prim", s.prim},
                    {"args", s.args},
                    {"operator", s.op},
                    {"depth", s.depth},
                    {"ok", s.ok}});
  }
  j["plan"] = plan;
  const auto& st = r.stats;
  j["stats"] = {{"problems", st.problems}, {"longest", st.longest},       {"steps", st.steps},
                {"replans", st.replans},   {"expansions", st.expansions}, {"seconds", st.seconds}};
  if (st.peak_memory_mb >= 0) j["stats"]["peak_memory_mb"] = std::round(st.peak_memory_mb * 10) / 10;
  j["final"] = {{"holds", r.final_holds}, {"literals", r.final_literals}};
  if (r.peephole_enabled) {
    // Beside "stats", whose keys docs/cli.md fixes: the peephole's share of them.
    j["peephole"] = {{"plans", st.peephole.plans},
                     {"adopted", st.peephole.adopted},
                     {"expansions", st.peephole.expansions},
                     {"seconds", st.peephole.seconds}};
  }
  if (r.status != planner::Outcome::kSolved) j["explanation"] = r.explanation;
  if (tree) j["tree"] = tree_json(r.tree);
  return j;
}

std::string tree_dot(const TreeNode& root) {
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
    out += "  n" + std::to_string(id) + " [label=\"" + esc("{" + join(n.goal) + "}") + "\\n" + n.outcome;
    if (!n.peephole.empty()) {
      out += n.peephole == "adopted" ? " (peephole: flat plan adopted)" : " (peephole: no flat plan)";
    }
    for (size_t i = 0; i < n.plan.size(); ++i) out += "\\l" + std::to_string(i + 1) + ") " + esc(n.plan[i]);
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

std::string ipc_plan(const RunResult& r) {
  std::string out;
  for (const auto& s : r.steps) {
    if (!s.ok) continue;
    out += "(" + s.prim;
    for (const auto& a : s.args) out += " " + a;
    out += ")\n";
  }
  return out;
}

}  // namespace hpn::cli
