// The viewer's document and page (see viewer_page.h).
#include "cli/viewer_page.h"

#include <functional>
#include <utility>
#include <vector>

#include "cli/output.h"
#include "geometry/svg.h"
#include "planner/run_text.h"

namespace hpn::cli {

using nlohmann::ordered_json;

namespace {

// The tree with ids in depth-first order and each node's executed steps.
ordered_json tree_document(const planner::Task& task, const planner::TreeNode& root) {
  int next = 0;
  std::function<ordered_json(const planner::TreeNode&, int)> visit = [&](const planner::TreeNode& n,
                                                                         int depth) {
    ordered_json j;
    j["id"] = next++;
    j["depth"] = depth;
    j["goal"] = planner::lits_text(task, n.goal);
    ordered_json levels = ordered_json::array();
    for (const auto& [op, l] : n.levels) levels.push_back({planner::op_name(task, op), l});
    j["levels"] = levels;
    ordered_json plan = ordered_json::array();
    for (const auto& st : n.plan)
      plan.push_back({{"text", planner::planned_call(task, st)}, {"abstract", st.abstract}});
    j["plan"] = plan;
    j["plans"] = n.plans;
    j["outcome"] = planner::node_outcome_name(n.outcome);
    if (n.peephole != planner::PeepholeResult::kNotTried) {
      j["peephole"] = n.peephole == planner::PeepholeResult::kAdopted ? "flat plan adopted" : "no flat plan";
    }
    j["first"] = n.first_step;
    j["end"] = n.end_step;
    ordered_json kids = ordered_json::array();
    for (const auto& c : n.children) kids.push_back(visit(c, depth + 1));
    j["children"] = kids;
    return j;
  };
  return visit(root, 0);
}

// Inside <script>, "</" could end the element: JSON allows "<\/" for it.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size() + 16);
  for (size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && (json[i + 1] == '/' || json[i + 1] == '!')) out += "\\";
  }
  return out;
}

// The template with each marker replaced, markers looked for in the template only.
std::string fill(const std::string& tmpl, const std::vector<std::pair<std::string, std::string>>& with) {
  std::string out;
  size_t at = 0;
  while (at < tmpl.size()) {
    size_t best = std::string::npos, which = 0;
    for (size_t i = 0; i < with.size(); ++i) {
      size_t f = tmpl.find(with[i].first, at);
      if (f < best) best = f, which = i;
    }
    if (best == std::string::npos) break;
    out.append(tmpl, at, best - at);
    out += with[which].second;
    at = best + with[which].first.size();
  }
  if (at < tmpl.size()) out.append(tmpl, at, std::string::npos);
  return out;
}

}  // namespace

ordered_json viewer_document(const planner::RunResult* run, const planner::Task& task,
                             const RunRecorder& rec) {
  const ir::Module& m = task.module;
  ordered_json d;
  d["domain"] = m.name(m.domain_name);
  d["problem"] = m.name(m.problem.name);
  d["scene"] = rec.scene();
  d["initial"] = rec.initial_literals();
  if (!run) {
    d["status"] = "world";
    d["steps"] = ordered_json::array();
    d["frames"] = ordered_json::array();
    if (rec.geometric()) d["bodies"] = bodies_json(*rec.geometric());
    return d;
  }
  ordered_json summary = json_output(*run, task, false);

  d["status"] = summary["status"];
  d["stats"] = summary["stats"];
  if (summary.contains("explanation")) d["explanation"] = summary["explanation"];
  d["final"] = summary["final"];
  if (rec.geometric()) d["bodies"] = bodies_json(*rec.geometric());
  ordered_json steps = ordered_json::array();
  for (const auto& s : run->steps) {
    steps.push_back({{"text", planner::step_call(task, s)},
                     {"prim", planner::prim_name(task, s)},
                     {"operator", planner::op_name(task, s.op)},
                     {"depth", s.depth},
                     {"ok", s.ok}});
  }
  d["steps"] = steps;
  d["tree"] = tree_document(task, run->tree);
  d["frames"] = rec.frames();
  return d;
}

std::string viewer_page(const ordered_json& doc) {
  std::string title = doc.value("problem", std::string()) + " (" + doc.value("domain", std::string()) + ")";
  std::string escaped = geometry::xml_escape(title);
  return fill(kViewerHtml, {{"{{TITLE}}", escaped},
                            {"/*{{CSS}}*/", kViewerCss},
                            {"/*{{JS}}*/", kViewerJs},
                            {"{{DATA}}", script_safe(doc.dump(-1, ' ', true))}});
}

}  // namespace hpn::cli
