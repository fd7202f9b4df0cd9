// The registry of external built-ins and the world that routes to them
// (extensions.h). Plugins are loaded in plugin.cc.
#include "driver/extensions.h"

#include <dlfcn.h>

#include <map>

#include "planner/symbolic_world.h"

namespace hpn::driver {

using planner::CallResult;
using planner::ValueId;

Extensions::Extensions() = default;

Extensions::~Extensions() {
  builtins_.clear();  // their functions may live in the libraries
  for (void* h : libraries_) dlclose(h);
}

void Extensions::add(ExternalBuiltin b) {
  auto it = index_.find(b.name);
  if (it != index_.end()) {
    builtins_[it->second] = std::move(b);
    return;
  }
  index_.emplace(b.name, builtins_.size());
  builtins_.push_back(std::move(b));
}

const ExternalBuiltin* Extensions::find(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? nullptr : &builtins_[it->second];
}

bool Extensions::remove(const std::string& name) {
  auto it = index_.find(name);
  if (it == index_.end()) return false;
  builtins_.erase(builtins_.begin() + static_cast<std::ptrdiff_t>(it->second));
  index_.clear();
  for (size_t i = 0; i < builtins_.size(); ++i) index_.emplace(builtins_[i].name, i);
  return true;
}

std::vector<std::string> Extensions::names() const {
  std::vector<std::string> out;
  for (const auto& b : builtins_) out.push_back(b.name);
  return out;
}

std::string builtin_line(const ExternalBuiltin& b) {
  return "builtin " + std::string(ir::builtin_kind_name(b.kind)) + " " + b.name + b.signature + "\n";
}

std::vector<std::pair<std::string, std::string>> Extensions::declarations() const {
  std::map<std::string, std::string> by_origin;
  for (const auto& b : builtins_) {
    if (!b.signature.empty()) by_origin[b.origin] += builtin_line(b);
  }
  return {by_origin.begin(), by_origin.end()};
}

ExtendedWorld::ExtendedWorld(std::unique_ptr<planner::World> inner, const Extensions& ext,
                             planner::Task& task)
    : inner_(std::move(inner)), task_(task) {
  const auto& sigs = task.module.builtins;
  route_.resize(sigs.size(), nullptr);
  for (size_t i = 0; i < sigs.size(); ++i) {
    if (sigs[i].declared()) route_[i] = ext.find(sigs[i].name);
  }
  for (size_t i = 0; i < task.object_names.size(); ++i)
    entities_.emplace(task.object_names[i], task.object_values[i]);
}

CallResult ExtendedWorld::run(const ExternalBuiltin& e, ir::BuiltinId b, const std::vector<ValueId>& args) {
  const ir::BuiltinSig& sig = task_.module.builtins[b.index()];
  CallResult r = e.fn(ExternalCall{task_, sig, args, entities_});
  if (!r.ok) errors_.push_back(sig.name + ": " + r.error);
  return r;
}

ValueId ExtendedWorld::test(ir::BuiltinId t, const std::vector<ValueId>& args) {
  const ExternalBuiltin* e = route(t);
  if (!e) return inner_->test(t, args);
  CallResult r = run(*e, t, args);
  if (!r.ok) return planner::kNoValue;
  if (r.value != planner::kTrue && r.value != planner::kFalse) {
    errors_.push_back(task_.module.builtins[t.index()].name + ": a test must answer a bool, not " +
                      task_.print(r.value));
    return planner::kNoValue;
  }
  return r.value;
}

CallResult ExtendedWorld::call(ir::BuiltinId fn, const std::vector<ValueId>& args) {
  const ExternalBuiltin* e = route(fn);
  if (!e) return inner_->call(fn, args);
  CallResult r = run(*e, fn, args);
  if (r.ok && task_.module.builtins[fn.index()].kind == ir::BuiltinKind::kSuggester &&
      task_.values.kind(r.value) != planner::VKind::kSeq) {
    return CallResult{false, planner::kNothing,
                      "a suggester must answer a sequence, not " + task_.print(r.value)};
  }
  return r;
}

planner::ExecResult ExtendedWorld::execute(const planner::StepInstance& step) {
  const ExternalBuiltin* e = step.has_prim ? route(step.prim_builtin) : nullptr;
  if (!inner_->geometric()) {
    // The symbolic world's check, with computed preconditions asked here,
    // where the declared tests are answered.
    planner::ExecResult pre = planner::check_preconditions(task_, step, *this);
    if (!pre.ok || !e) {
      if (pre.ok) ++changes_;
      return pre;
    }
  } else if (!e) {
    return inner_->execute(step);
  }
  CallResult r = run(*e, step.prim_builtin, step.prim_args);
  // Even a refusal may teach the implementation something (a road found
  // closed), so its memoised answers are asked again either way.
  ++changes_;
  if (!r.ok) return planner::ExecResult{false, r.error};
  return planner::ExecResult{true, ""};
}

std::vector<std::string> ExtendedWorld::errors() const {
  std::vector<std::string> all = inner_->errors();
  all.insert(all.end(), errors_.begin(), errors_.end());
  return all;
}

}  // namespace hpn::driver
