// Formatting of a run's result: the text form and the JSON object of docs/cli.md
// (with, in a geometric world, the geometry of each executed step), the
// planning-and-execution tree as indented text, JSON and Graphviz DOT, and
// the IPC plan format.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "planner/hpn.h"

namespace hpn::stdlib {
class GeometricWorld;
}

namespace hpn::cli {

std::string format_seconds(double s);
// The last line of the text form, `STATUS: problems=… seconds=…` (with its
// newline), and the JSON form's "stats": also for a run the time limit ended
// before it began (RunStats all zero).
std::string summary_line(planner::Outcome status, const planner::RunStats& st);
nlohmann::ordered_json stats_json(const planner::RunStats& st);
// Each prints the run's data with the names and values of `task`, the task
// the run was made on.
std::string text_output(const planner::RunResult& r, const planner::Task& task, bool tree);
nlohmann::ordered_json json_output(const planner::RunResult& r, const planner::Task& task, bool tree);
// For a run in hpn's geometric world, adds "geometry" to a solve document,
// after every other key: per executed (ok) step, the motions the world
// carried out (waypoints, the body carried), the made regions it was given
// (a footprint as its body and pose) and where a body put down came to
// rest (docs/cli.md; read by tests/geo_check). Nothing when the world's
// record does not match the run's steps.
void add_geometry(const stdlib::GeometricWorld& world, const planner::RunResult& r, const planner::Task& task,
                  nlohmann::ordered_json* doc);
std::string tree_dot(const planner::TreeNode& root, const planner::Task& task);
std::string ipc_plan(const planner::RunResult& r, const planner::Task& task);

}  // namespace hpn::cli
