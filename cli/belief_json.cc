// See belief_json.h.
#include "cli/belief_json.h"

#include <cmath>

#include "stdlib/geo_world.h"

namespace hpn::cli {

using nlohmann::ordered_json;

namespace {
// Metres to the micrometre, so that the document is the same on every run.
double um(double v) { return std::round(v * 1e6) / 1e6; }
ordered_json xy(const geometry::Vec2& p) { return {um(p.x()), um(p.y())}; }
}  // namespace

BeliefRecorder::BeliefRecorder(const stdlib::GeometricWorld& world) : world_(world) {
  const auto& beliefs = world.belief_state().beliefs();
  for (size_t o = 0; o < beliefs.size(); ++o) {
    if (beliefs[o].uncertain()) uncertain_.push_back(static_cast<int>(o));
  }
  initial_ = snapshot();
  const ir::Module& m = world.scene().m;
  truth_ = ordered_json::object();
  for (int o : uncertain_) {
    const auto& t = world.belief_state().truth()[static_cast<size_t>(o)];
    truth_[m.name(m.problem.objects[static_cast<size_t>(o)].name)] = {um(t.x), um(t.y), um(t.theta)};
  }
}

ordered_json BeliefRecorder::snapshot() const {
  const ir::Module& m = world_.scene().m;
  ordered_json out = ordered_json::object();
  for (int o : uncertain_) {
    const auto& b = world_.belief_state().beliefs()[static_cast<size_t>(o)];
    const auto& body = world_.scene().bodies[static_cast<size_t>(o)];
    ordered_json j;
    if (body.held) {
      j["held"] = true;
    } else if (b.modes.size() == 1) {
      j["mean"] = xy(b.modes[0].mean);
      j["sigma"] = um(b.modes[0].sigma);
    } else {
      ordered_json poses = ordered_json::array();
      for (const auto& mode : b.modes) {
        ordered_json p = {{"at", xy(mode.mean)}, {"p", um(mode.w)}};
        if (mode.sigma > 0) p["sigma"] = um(mode.sigma);
        poses.push_back(p);
      }
      j["poses"] = poses;
    }
    out[m.name(m.problem.objects[static_cast<size_t>(o)].name)] = j;
  }
  return out;
}

void BeliefRecorder::on_step(const planner::ExecutedStep& step) {
  const ir::Module& m = world_.scene().m;
  ordered_json s = {{"step", steps_.size() + 1}};
  if (step.ok && m.name(step.prim) == "look") {
    ordered_json seen = ordered_json::array();
    for (const auto& d : world_.belief_state().detections())
      seen.push_back(
          {{"body", m.name(m.problem.objects[static_cast<size_t>(d.body)].name)}, {"at", xy(d.at)}});
    s["detections"] = seen;
  }
  s["belief"] = snapshot();
  steps_.push_back(s);
}

ordered_json BeliefRecorder::document(const planner::RunResult& run) const {
  ordered_json d;
  d["confidence"] = world_.scene().m.problem.world.belief.confidence;
  d["believed"] = run.believed < 0 ? ordered_json(nullptr) : ordered_json(um(run.believed));
  d["truth"] = truth_;
  d["initial"] = initial_;
  d["steps"] = steps_;
  return d;
}

}  // namespace hpn::cli
