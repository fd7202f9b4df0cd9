// Formatting of a run's result: the text form and the JSON object of docs/cli.md,
// the planning-and-execution tree as indented text, JSON and Graphviz DOT,
// and the IPC plan format.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "planner/hpn.h"

namespace hpn::cli {

std::string format_seconds(double s);
std::string text_output(const planner::RunResult& r, bool tree);
nlohmann::ordered_json json_output(const planner::RunResult& r, const std::string& domain,
                                   const std::string& problem, bool tree);
std::string tree_dot(const planner::TreeNode& root);
std::string ipc_plan(const planner::RunResult& r);

}  // namespace hpn::cli
