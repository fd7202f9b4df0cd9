// The goal-count heuristic: the number of the goal's literals that are false
// in the current state (regression), or of the ground goal's facts a state
// lacks (progression). Cheap and blind: it cannot tell a literal one step
// away from one behind a tower of others, and it never finds a goal
// unreachable.
#include "planner/grounding.h"
#include "planner/heuristic.h"

namespace hpn::planner {
namespace {

class GoalCountHeuristic : public Heuristic {
 public:
  GoalCountHeuristic(Task& task, World& world) : task_(task), world_(world) {}
  double estimate(const Goal& g) override {
    uint32_t n = 0;
    for (size_t i = 0; i < g.size(); ++i) n += task_.holds(g.at(i), world_) ? 0 : 1;
    return n;
  }

 private:
  Task& task_;
  World& world_;
};

class GoalCountProgression : public StateHeuristic {
 public:
  explicit GoalCountProgression(const GroundTask& task) : t_(task) {}
  double estimate(const uint64_t* state, std::vector<uint32_t>* preferred) override {
    if (preferred) preferred->clear();
    double n = 0;
    for (uint32_t g : t_.goal) n += !((state[g / 64] >> (g % 64)) & 1);
    return n;
  }
  uint64_t work() const override { return 0; }
  std::vector<uint32_t> unreachable_goal(const uint64_t* /*state*/) override { return {}; }

 private:
  const GroundTask& t_;
};

}  // namespace

std::unique_ptr<Heuristic> make_goal_count_regression(Task& task, World& world, const Levels& /*levels*/,
                                                      const Goal& /*root*/, InstanceCache& /*instances*/) {
  return std::make_unique<GoalCountHeuristic>(task, world);
}

std::unique_ptr<StateHeuristic> make_goal_count_progression(const GroundTask& task, bool /*unit_costs*/) {
  return std::make_unique<GoalCountProgression>(task);
}

}  // namespace hpn::planner
