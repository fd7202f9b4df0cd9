// The belief of a partially observed run in `hpn solve --json` (BELIEF.md
// section 3, docs/belief.md): for every uncertain body the belief before the
// run and after each executed step, and what each look saw, recorded while
// the run goes (through HpnOptions::on_step).
#pragma once
#include <nlohmann/json.hpp>

#include "planner/hpn.h"

namespace hpn::stdlib {
class GeometricWorld;
}

namespace hpn::cli {

class BeliefRecorder {
 public:
  // `world` must have a belief (GeometricWorld::belief()).
  explicit BeliefRecorder(const stdlib::GeometricWorld& world);
  void on_step(const planner::ExecutedStep& step);
  // {"confidence", "believed", "initial", "truth", "steps": [...]}.
  nlohmann::ordered_json document(const planner::RunResult& run) const;

 private:
  nlohmann::ordered_json snapshot() const;
  const stdlib::GeometricWorld& world_;
  std::vector<int> uncertain_;  // the bodies uncertain at the start
  nlohmann::ordered_json initial_, truth_, steps_ = nlohmann::ordered_json::array();
};

}  // namespace hpn::cli
