// The goal-count heuristic: the number of the goal's literals that are false
// in the current state. Cheap and blind: it cannot tell a literal one step
// away from one behind a tower of others.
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

}  // namespace

std::unique_ptr<Heuristic> make_goal_count_heuristic(Task& task, World& world) {
  return std::make_unique<GoalCountHeuristic>(task, world);
}

}  // namespace hpn::planner
