// Formatting of a run's result: the text form and the JSON object of docs/cli.md,
// the planning-and-execution tree as indented text, JSON and Graphviz DOT,
// and the IPC plan format.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "planner/hpn.h"

namespace hpn::cli {

std::string format_seconds(double s);
// Each prints the run's data with the names and values of `task`, the task
// the run was made on.
std::string text_output(const planner::RunResult& r, const planner::Task& task, bool tree);
nlohmann::ordered_json json_output(const planner::RunResult& r, const planner::Task& task, bool tree);
std::string tree_dot(const planner::TreeNode& root, const planner::Task& task);
std::string ipc_plan(const planner::RunResult& r, const planner::Task& task);

}  // namespace hpn::cli
