// The primitives of the geometric world, simulated for real (geo_exec.cc):
// each checks the gripper, where the body is, and the whole motion against
// the obstacles and the bodies where they truly are, with FCL, and changes
// nothing when it cannot be done. Each one carried out moves the scene on
// (its version), tells the belief state what it observed, and is recorded:
// its motions and where a body put down came to rest.
#pragma once
#include <string>
#include <vector>

#include "planner/world.h"
#include "stdlib/geo_belief_state.h"
#include "stdlib/geo_scene.h"
#include "stdlib/geo_suggesters.h"

namespace hpn::stdlib {

class Executor {
 public:
  // `slip`: metres a body put down slips by, at most (--slip).
  Executor(Scene& scene, BeliefState& beliefs, Suggesters& suggesters, double slip)
      : s_(scene), bs_(beliefs), sg_(suggesters), slip_(slip) {}

  planner::ExecResult execute(const planner::StepInstance& step);

  struct Executed {
    Path2 path;
    int carried = -1;
    bool ok = true;
  };
  // One per primitive carried out (a successful execute()), in order: its
  // motions, executed()[first_motion, first_motion + motions), and, when
  // it put a body down, which and where that body came to rest (after a
  // slip). `hpn solve --json` exports them ("geometry", docs/cli.md) for
  // the independent checker of tests/geo_check.
  struct Done {
    size_t first_motion = 0;
    size_t motions = 0;
    int put_down = -1;
    Pose2 rest;
  };
  const std::vector<Executed>& executed() const { return executed_; }
  const std::vector<Done>& done() const { return done_; }
  // How far the body the last `place` put down slipped from its placement (0: none).
  double last_slip() const { return last_slip_; }

  // The check every motion of a primitive passes before it is carried out:
  // the robot with body `carried` (-1: none) along the path, against the
  // fixed obstacles, the workspace boundary and every body down but
  // `ignore_body`; on false `*why` says what it hits.
  bool motion_clear(const Path2& path, int carried, int ignore_body, std::string* why);
  // Is the path, re-checked every `step` metres, clear of the fixed obstacles
  // and the workspace boundary for the robot carrying its body?
  bool path_clear_of_fixed(ValueId path, double step) const;

 private:
  planner::ExecResult execute_unguarded(const planner::StepInstance& step);
  planner::ExecResult pick(int o, uint32_t at, uint32_t path);
  planner::ExecResult place(int o, uint32_t at, uint32_t path);
  planner::ExecResult wash(const planner::StepInstance& step, int o);
  planner::ExecResult clean_room(uint32_t room, const char* what);
  planner::ExecResult look(uint32_t at, uint32_t path);
  // A motion refused because it met body last_hit_'s true footprint tells
  // where that body is: the belief takes it as a detection.
  void observe_contact();

  Scene& s_;
  BeliefState& bs_;
  Suggesters& sg_;
  double slip_ = 0;
  std::vector<Executed> executed_;
  std::vector<Done> done_;
  double last_slip_ = 0;
  int last_hit_ = -1;
};

}  // namespace hpn::stdlib
