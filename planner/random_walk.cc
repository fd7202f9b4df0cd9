// Random walks in a symbolic world (random_walk.h).
#include "planner/random_walk.h"

#include <algorithm>
#include <map>

#include "planner/symbolic_world.h"

namespace hpn::planner {

RandomWalk::RandomWalk(Task& task, World& world, uint64_t seed)
    : task_(task), world_(world), inst_(task, world, nullptr), rng_(seed) {}

// Every literal of fluent f over the problem's objects and values that its
// signature admits: the targets an operator of f may be instantiated for.
void RandomWalk::candidate_targets(ir::FluentId f, std::vector<Lit>* out) {
  const ir::Fluent& fl = task_.module.fluent(f);
  std::vector<ValueId> values{kTrue, kFalse, kNothing};
  values.insert(values.end(), task_.object_values.begin(), task_.object_values.end());
  values.insert(values.end(), task_.region_values.begin(), task_.region_values.end());
  std::vector<ValueId> admitted;
  for (ValueId v : values) {
    if (task_.has_type(v, fl.value)) admitted.push_back(v);
  }
  std::vector<std::vector<ValueId>> domains;
  for (const auto& p : fl.params) {
    domains.emplace_back();
    for (const auto* vs : {&task_.object_values, &task_.region_values}) {
      for (ValueId v : *vs) {
        if (task_.has_type(v, p.type)) domains.back().push_back(v);
      }
    }
    if (domains.back().empty()) return;
  }
  std::vector<size_t> at(domains.size(), 0);
  std::vector<ValueId> args(domains.size());
  for (;;) {
    for (size_t i = 0; i < at.size(); ++i) args[i] = domains[i][at[i]];
    AtomId atom = task_.atoms.intern(f, args);
    for (ValueId v : admitted) out->push_back(Lit{atom, v});
    size_t i = at.size();
    while (i > 0 && ++at[i - 1] == domains[i - 1].size()) at[--i] = 0;
    if (i == 0) return;
  }
}

void RandomWalk::options(std::vector<PrimitiveOption>* ok, std::vector<PrimitiveOption>* refused) {
  const ir::Module& m = task_.module;
  // A step is applicable when any of its instances is (blocks' unstack is
  // both Unstack's and Uncover's): refused ones are settled at the end.
  std::map<std::pair<std::string, std::vector<ValueId>>, size_t> seen;  // -> index in `all`
  std::vector<PrimitiveOption> all;
  std::vector<bool> applicable;
  std::vector<Lit> targets;
  for (size_t o = 0; o < m.operators.size(); ++o) {
    const ir::Operator& op = m.operators[o];
    if (!op.has_prim || m.fluent(op.target.fluent).computed) continue;
    targets.clear();
    candidate_targets(op.target.fluent, &targets);
    for (Lit lit : targets) {
      Goal g({lit.packed()});
      inst_.instances(ir::OperatorId(static_cast<uint32_t>(o)), lit, g, [&](StepInstance& si) {
        if (!si.has_prim) return;
        auto key = std::make_pair(m.name(si.prim), si.prim_args);
        bool holds = check_preconditions(task_, si, world_).ok;
        auto [it, fresh] = seen.emplace(key, all.size());
        if (fresh) {
          all.push_back(PrimitiveOption{key.first, key.second, si});
          applicable.push_back(holds);
        } else if (holds && !applicable[it->second]) {
          all[it->second].inst = si;
          applicable[it->second] = true;
        }
      });
    }
  }
  for (size_t i = 0; i < all.size(); ++i) (applicable[i] ? ok : refused)->push_back(std::move(all[i]));
}

std::vector<Lit> RandomWalk::holding() {
  std::vector<Lit> out;
  const Store& s = task_.state.store;
  for (AtomId a = 0; a < task_.atoms.size(); ++a) {
    if (task_.is_computed(a)) continue;
    ValueId v = task_.stored_value(s, a);
    bool boolean = task_.is_bool(task_.atoms.fluent(a));
    if (boolean ? v == kTrue : v != kNoValue) out.push_back(Lit{a, v});
  }
  // Computed atoms over the problem's objects and named regions only (not
  // over the regions and paths suggesters made), asked of the world.
  std::vector<Lit> computed;
  for (size_t f = 0; f < task_.module.fluents.size(); ++f) {
    if (task_.module.fluents[f].computed)
      candidate_targets(ir::FluentId(static_cast<uint32_t>(f)), &computed);
  }
  for (Lit l : computed) {
    bool boolean = task_.is_bool(task_.atoms.fluent(l.atom));
    if ((!boolean || l.value == kTrue) && task_.current(l.atom, world_) == l.value) out.push_back(l);
  }
  return out;
}

bool RandomWalk::step(size_t refusals, WalkStep* out) {
  std::vector<PrimitiveOption> ok, refused;
  options(&ok, &refused);
  if (ok.empty()) return false;
  PrimitiveOption& chosen = ok[draw(ok.size())];
  out->prim = chosen.prim;
  out->args = chosen.args;
  out->before = holding();
  out->refused.clear();
  for (size_t k = 0; k < refusals && !refused.empty(); ++k) {
    size_t i = draw(refused.size());
    out->refused.push_back(std::move(refused[i]));
    refused[i] = std::move(refused.back());
    refused.pop_back();
  }
  if (!world_.execute(chosen.inst).ok) return false;
  inst_.apply_effects(chosen.inst);
  out->after = holding();
  return true;
}

}  // namespace hpn::planner
