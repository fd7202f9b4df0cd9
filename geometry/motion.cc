// OMPL-backed motion planning in SE(2).
#include "geometry/motion.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

namespace hpn::geometry {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
bool seeded = false;

// OMPL's path as poses, its ends exactly the request's.
Path2 poses_of(const og::PathGeometric& p, const MotionRequest& r) {
  Path2 out;
  for (size_t i = 0; i < p.getStateCount(); ++i) {
    const auto* se2 = p.getState(i)->as<ob::SE2StateSpace::StateType>();
    out.poses.push_back(Pose2{se2->getX(), se2->getY(), se2->getYaw()});
  }
  out.poses.front() = r.from;
  out.poses.back() = r.to;
  return out;
}
}  // namespace

// OMPL draws each new generator's seed from one process-wide sequence;
// restarting that sequence makes a run in a long-lived process (the Python
// module) sample exactly as a fresh `hpn solve` does.
void seed_motion_planning(uint32_t seed) {
  seeded = true;
  ompl::msg::noOutputHandler();
  ompl::RNG::setSeed(seed == 0 ? 1 : seed);
}

bool path_clear(const CollisionScene& scene, const Footprint& fp, const Path2& path,
                const std::vector<int>& ignore, double step, double turn, int* owner) {
  Path2 dense = densify(path, step, turn);
  for (const auto& pose : dense.poses) {
    int who = scene.first_collision(fp, pose, ignore);
    if (who >= 0) {
      if (owner) *owner = who;
      return false;
    }
  }
  return true;
}

std::optional<Path2> plan_motion(const MotionRequest& r) {
  if (!seeded) seed_motion_planning(1);
  const Footprint& fp = r.footprint;
  auto valid = [&](const Pose2& p) {
    if (p.x < r.bounds.lo.x() || p.x > r.bounds.hi.x() || p.y < r.bounds.lo.y() || p.y > r.bounds.hi.y())
      return false;
    for (const Avoid& a : r.avoid) {
      if (a.scene->collides(fp, p, a.ignore)) return false;
    }
    return true;
  };
  auto clear = [&](const Path2& path) {
    for (const Avoid& a : r.avoid) {
      if (!path_clear(*a.scene, fp, path, a.ignore, 0.01, 0.02)) return false;
    }
    return true;
  };
  if (!valid(r.from) || !valid(r.to)) return std::nullopt;
  // A straight segment is tried first: most short moves need no search.
  Path2 direct{{r.from, r.to}};
  if (clear(direct)) return direct;

  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0, r.bounds.lo.x());
  b.setHigh(0, r.bounds.hi.x());
  b.setLow(1, r.bounds.lo.y());
  b.setHigh(1, r.bounds.hi.y());
  space->setBounds(b);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([&](const ob::State* s) {
    const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    return valid(Pose2{se2->getX(), se2->getY(), se2->getYaw()});
  });
  // About one centimetre between checked states.
  double extent = space->getMaximumExtent();
  ss.getSpaceInformation()->setStateValidityCheckingResolution(std::min(0.01, 0.01 / extent));
  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(r.from.x, r.from.y);
  start->setYaw(r.from.theta);
  goal->setXY(r.to.x, r.to.y);
  goal->setYaw(r.to.theta);
  ss.setStartAndGoalStates(start, goal);
  ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  ss.setup();
  // A budget of iterations, not of time, so that the same request gives the
  // same path on a slower machine or under a sanitizer; the clock only
  // stops a search that runs far over.
  uint64_t iterations = 0;
  const uint64_t budget = static_cast<uint64_t>(20000 * r.time_limit) + 100;
  ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
      ob::PlannerTerminationCondition([&] { return ++iterations > budget; }),
      ob::timedPlannerTerminationCondition(10 * r.time_limit));
  // OMPL checks motions at its own resolution, in its own metric; a path it
  // accepts can still graze a piece between the poses `clear` checks (1 cm,
  // 0.02 rad), most often once shortcut round a corner. Then the path as
  // found is tried, and else a fresh search on what is left of the budget:
  // giving up there answered "no path" where the first search had one.
  for (int attempt = 0; attempt < 4; ++attempt) {
    if (attempt > 0) ss.clear();
    if (ss.solve(ptc) != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
    og::PathGeometric found = ss.getSolutionPath();
    og::PathGeometric path = found;
    og::PathSimplifier simplifier(ss.getSpaceInformation());
    simplifier.reduceVertices(path, 0, 0, 0.33);
    simplifier.shortcutPath(path, 0, 0, 0.33, 0.005);
    simplifier.reduceVertices(path);
    Path2 out = poses_of(path, r);
    if (clear(out)) return out;
    Path2 plain = poses_of(found, r);
    if (clear(plain)) return plain;
  }
  return std::nullopt;
}

}  // namespace hpn::geometry
