// Built-ins implemented outside hpn: C++ plugins (through the C ABI of
// hpn_plugin.h, loaded by load_plugin) and Python (python/), kept by name
// with the signature they bring, and the world wrapper that sends a
// declared built-in's calls to its implementation and everything else to the
// world underneath. docs/extending.md describes the three ways in.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "ir/module.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::driver {

// One call of an external built-in: its signature, its arguments and the
// task they are values of.
struct ExternalCall {
  planner::Task& task;
  const ir::BuiltinSig& sig;
  const std::vector<planner::ValueId>& args;
  const std::unordered_map<std::string, planner::ValueId>& entities;  // object name -> value
};

// The answer: a test's bool, a function's value, a suggester's sequence, or
// for a primitive only ok; !ok carries why (a failed call, a refused step).
using ExternalFn = std::function<planner::CallResult(const ExternalCall&)>;

struct ExternalBuiltin {
  std::string name;
  ir::BuiltinKind kind = ir::BuiltinKind::kFunction;
  std::string signature;  // "(a: City, b: City): real", in .hpn syntax; may be empty
  std::string origin;     // the plugin's path, "python", ...: where diagnostics say it came from
  ExternalFn fn;
};

class Extensions {
 public:
  Extensions();
  ~Extensions();
  Extensions(const Extensions&) = delete;
  Extensions& operator=(const Extensions&) = delete;

  // Registers an implementation; a later one of the same name replaces it.
  void add(ExternalBuiltin b);
  // Loads every built-in of a plugin; false with why when it cannot.
  bool load_plugin(const std::string& path, std::string* error);
  const ExternalBuiltin* find(const std::string& name) const;
  // Forgets a registration; false when there was none.
  bool remove(const std::string& name);
  // The registered names, in registration order.
  std::vector<std::string> names() const;
  bool empty() const { return builtins_.empty(); }
  // The registrations with a signature, as `builtin` lines per origin, for
  // frontend::Compilation::add_registered.
  std::vector<std::pair<std::string, std::string>> declarations() const;

 private:
  std::vector<ExternalBuiltin> builtins_;
  std::unordered_map<std::string, size_t> index_;
  std::vector<void*> libraries_;  // dlopen handles, closed last
};

// `builtin KIND NAME(SIGNATURE)` for one registration.
std::string builtin_line(const ExternalBuiltin& b);

// A world whose declared built-ins that `ext` implements run there; all the
// rest (and every primitive of a geometric world) goes to `inner`. Messages
// of failed external calls are kept for the run's explanation.
class ExtendedWorld : public planner::World {
 public:
  ExtendedWorld(std::unique_ptr<planner::World> inner, const Extensions& ext, planner::Task& task);
  bool geometric() const override { return inner_->geometric(); }
  uint64_t version() const override { return inner_->version() + (changes_ << 32); }
  planner::ValueId test(ir::BuiltinId t, const std::vector<planner::ValueId>& args) override;
  planner::CallResult call(ir::BuiltinId fn, const std::vector<planner::ValueId>& args) override;
  planner::ExecResult execute(const planner::StepInstance& step) override;
  planner::ValueId home() override { return inner_->home(); }
  uint64_t fingerprint() const override { return inner_->fingerprint() ^ changes_; }
  int move_order(planner::ValueId v) const override { return inner_->move_order(v); }
  std::vector<std::string> errors() const override;
  planner::World& inner() { return *inner_; }

 private:
  const ExternalBuiltin* route(ir::BuiltinId b) const {
    return b.valid() && b.index() < route_.size() ? route_[b.index()] : nullptr;
  }
  planner::CallResult run(const ExternalBuiltin& e, ir::BuiltinId b,
                          const std::vector<planner::ValueId>& args);

  std::unique_ptr<planner::World> inner_;
  planner::Task& task_;
  std::vector<const ExternalBuiltin*> route_;  // by BuiltinId
  std::unordered_map<std::string, planner::ValueId> entities_;
  uint64_t changes_ = 0;  // external primitives executed
  std::vector<std::string> errors_;
};

}  // namespace hpn::driver
