// What the HTML viewer shows of a run, recorded while it runs: the scene
// (workspace, obstacles, regions, bodies, robot) once, and after every
// executed step the world's motions during it (paths, the body carried, the
// volume swept), the regions it named, the bodies' poses, whether the body
// put down slipped, and the literals of the state that changed. The run's
// tree and statistics come from the RunResult; viewer_page.cc joins them.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "geometry/types.h"
#include "planner/hpn.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::stdlib {
class GeometricWorld;
}

namespace hpn::cli {

// The bodies' poses as `bodies` of `hpn solve --json` gives them:
// [{name, x, y, theta, held}], in millimetres and 1e-4 radians.
nlohmann::ordered_json bodies_json(const stdlib::GeometricWorld& world);
// Adds them to a solve document, beside "final" (whose keys docs/cli.md fixes).
void add_bodies(const stdlib::GeometricWorld& world, nlohmann::ordered_json* doc);

class RunRecorder {
 public:
  // Takes the state as it is now (before the run) as the first frame.
  // `world` is the run's geometric world (Pipeline::geometric(), which the
  // world the planner runs in may wrap), null for a symbolic one.
  RunRecorder(const planner::Task& task, const stdlib::GeometricWorld* world);
  // HpnOptions::on_step: called after each executed step.
  void on_step(const planner::ExecutedStep& step);

  // The scene (null for a symbolic world), the initial literals and one
  // frame per recorded step.
  nlohmann::ordered_json scene() const;
  const std::vector<std::string>& initial_literals() const { return initial_; }
  const nlohmann::ordered_json& frames() const { return frames_; }
  const stdlib::GeometricWorld* geometric() const { return geo_; }

 private:
  std::vector<std::string> literals_now() const;

  const planner::Task& task_;
  const stdlib::GeometricWorld* geo_ = nullptr;
  size_t motions_seen_ = 0;
  std::vector<std::string> initial_, last_;
  std::vector<nlohmann::ordered_json> last_bodies_;  // [x, y, theta, held] as last recorded
  // A partially observed world (docs/belief.md): the bodies uncertain at the
  // start, their belief then, and the true start poses.
  nlohmann::ordered_json belief_now() const;
  std::vector<int> uncertain_;
  nlohmann::ordered_json initial_belief_;
  std::vector<geometry::Pose2> initial_truth_;
  nlohmann::ordered_json frames_ = nlohmann::ordered_json::array();
};

}  // namespace hpn::cli
