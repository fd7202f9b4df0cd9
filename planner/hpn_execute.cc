// Executing concrete steps and finding the cycles of a run.
#include "planner/hpn_execute.h"

#include "planner/run_text.h"

namespace hpn::planner {

Executor::Executor(Task& task, World& world, const HpnOptions& opt, RunResult& result)
    : task_(task), world_(world), opt_(opt), result_(result), inst_(task, world, nullptr) {}

void Executor::start() { seen_[state_fingerprint()].push_back(0); }

bool Executor::all_pres_hold(const StepInstance& s) {
  for (size_t i = 0; i < s.step_pres(); ++i) {
    if (!task_.holds(s.pres[i].second, world_)) return false;
  }
  return true;
}

bool Executor::execute(const StepInstance& s, int depth) {
  if (!s.has_prim) {
    // A definitional step is achieved once its preconditions hold.
    if (all_pres_hold(s)) inst_.apply_effects(s);
    return false;
  }
  ExecutedStep rec;
  rec.op = s.op;
  rec.prim = s.prim;
  rec.args = s.prim_args;
  for (ValueId a : s.prim_args) {
    if (rec.path == kNoValue && task_.values.get(a).kind == VKind::kPath) rec.path = a;
  }
  rec.depth = depth;
  const std::string prim = task_.module.name(s.prim);
  ++result_.stats.steps;
  bool fault = opt_.fail_rate > 0 && task_.state.uniform() < opt_.fail_rate;
  if (fault) {
    rec.ok = false;
    last_failure_ = prim + " failed (injected fault)";
  } else {
    ExecResult r = world_.execute(s);
    rec.ok = r.ok;
    if (r.ok) rec.seen = world_.sightings();
    if (!r.ok) last_failure_ = prim + " was refused by the world: " + r.reason;
  }
  if (rec.ok) inst_.apply_effects(s);
  std::string printed = step_call(task_, rec);
  bool ok = rec.ok;
  result_.steps.push_back(std::move(rec));
  if (opt_.on_step) opt_.on_step(result_.steps.back());
  if (!ok) return false;
  history_.push_back({s, printed});
  std::vector<size_t>& visits = seen_[state_fingerprint()];
  if (visits.size() + 1 >= kRepeatVisits && !cycle_.pending) {
    cycle_ = Cycle{true, visits.back(), history_.size(), visits.size() + 1};
  }
  visits.push_back(history_.size());
  return true;
}

uint64_t Executor::state_fingerprint() const {
  uint64_t h = world_.fingerprint() ^ 0x9e3779b97f4a7c15ull;
  const auto& raw = task_.state.store.raw();
  for (size_t a = 0; a < raw.size(); ++a) {
    if (raw[a] == kNoValue || raw[a] == kFalse) continue;
    h = (h ^ (a * 0x100000001b3ull + raw[a])) * 0x100000001b3ull;
  }
  return h;
}

bool Executor::own_cycle(size_t start, Penalties& penalties, std::string* deviation, bool* stuck) {
  if (!cycle_.pending || cycle_.from < start) return false;
  std::string steps;
  for (size_t i = cycle_.from; i < cycle_.to; ++i) {
    penalties.add(history_[i].inst);
    steps += (i > cycle_.from ? ", " : "") + history_[i].printed;
  }
  *stuck = cycle_.visits >= kMaxVisits;
  *deviation = "the run came back to a state it had left (visit " + std::to_string(cycle_.visits) +
               "), after " + steps;
  cycle_.pending = false;
  return true;
}

}  // namespace hpn::planner
