// The run-time form of a compiled problem, in three parts with different
// rules, passed explicitly (no globals):
//   * the problem, frozen at construction: the module, the type hierarchy,
//     the interned values and names of its objects and regions, the top
//     goal (read-only members);
//   * the interning tables of values and atoms, which only grow: an id, once
//     given, always means the same value or atom;
//   * the run's mutable state, `state`: the symbolic store (initialised from
//     `init`, changed only by applying executed steps' effects) and the one
//     random generator.
// Memo tables of computed fluents and built-in calls (keyed by the world's
// version) are private caches.
#pragma once
#include <chrono>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "ir/module.h"
#include "planner/axioms.h"
#include "planner/state.h"
#include "planner/values.h"
#include "planner/world.h"

namespace hpn::planner {

class Task {
 public:
  // Past `deadline` (hpn solve's --timeout) it stops reading the problem's
  // init: `incomplete` says so, and the task is not to be planned with.
  explicit Task(const ir::Module& m, std::chrono::steady_clock::time_point deadline =
                                         std::chrono::steady_clock::time_point::max());

  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  // Literals of init or the goal that could not be evaluated (the type
  // checker should make this impossible), with where they were written.
  struct InitError {
    ir::SourceLoc loc;
    std::string message;
  };

 private:
  // The problem, built by the constructor and read through the members below.
  struct Problem {
    explicit Problem(const ir::TypeHierarchy& h) : hierarchy(h) {}
    ir::TypeHierarchy hierarchy;
    std::vector<ValueId> object_values, region_values;
    std::vector<std::string> object_names;
    std::vector<Lit> goal;
    std::vector<InitError> init_errors;
    Axioms axioms;
    bool incomplete = false;
  } p_;

 public:
  // The problem, read-only.
  const ir::Module& module;
  const std::vector<ValueId>& object_values = p_.object_values;  // by ObjectId, interned in declaration order
  const std::vector<ValueId>& region_values = p_.region_values;  // by RegionId
  const std::vector<std::string>& object_names = p_.object_names;
  const std::vector<Lit>& goal = p_.goal;  // the top goal, in the order written
  // The problem's ground rules of derived fluents: the store always holds
  // what they derive (recomputed after every change, Instantiator::apply_effects).
  const Axioms& axioms = p_.axioms;
  const ir::TypeHierarchy& hierarchy() const { return p_.hierarchy; }
  const std::vector<InitError>& init_errors() const { return p_.init_errors; }
  bool incomplete() const { return p_.incomplete; }

  // The interning tables: they only grow.
  ValueTable values;
  AtomTable atoms;

  // The run's mutable state.
  struct RunState {
    Store store;
    // The call's time and memory limits, which operator instantiation checks
    // too (an enumeration of one operator's instances can outlast any
    // budget); once one is passed, `cut` says which and instantiation yields
    // nothing, so a search that found nothing must say `limit`, not "no plan".
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    uint64_t memory_limit_mb = 0;  // 0: none
    enum class Cut { kNone, kTime, kMemory } cut = Cut::kNone;
    bool cut_short() const { return cut != Cut::kNone; }
    std::mt19937_64 rng{0};  // faults, slips, sampling
    // A uniform draw in [0, 1) from `rng`, the same on every platform.
    double uniform() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
  } state;

  // Does `lit` hold now? Stored atoms from the store (unset bools are false),
  // computed ones from the world's test (memoised per world version).
  bool holds(Lit lit, World& world);
  // Does every literal of g hold now?
  bool holds_all(const Goal& g, World& world);
  // The value of a stored atom in `s`: unset bool atoms read as false.
  ValueId stored_value(const Store& s, AtomId atom) const;
  ValueId current(AtomId atom, World& world);
  bool is_computed(AtomId atom) const;
  // A stored atom that no operator's target or side effect can match (by
  // fluent, constants and slot types): it keeps its initial value for the
  // whole run. Decided once per atom.
  bool is_static(AtomId atom);
  bool is_bool(ir::FluentId f) const;

  // Does value v belong to type t (entity subtyping, T? accepting nothing)?
  bool has_type(ValueId v, ir::TypeRef t) const;

  // The set of all objects of a type (subtypes included), computed once.
  ValueId objects_of(ir::TypeId type);

  // Memoised built-in call (functions and suggesters).
  CallResult call(ir::BuiltinId b, const std::vector<ValueId>& args, World& world);
  // How many times the world was asked (memo misses): the search reads the
  // clock after any of them, and otherwise only now and then.
  uint64_t world_calls() const { return memo_.world_calls; }

  std::string print(ValueId v) const { return values.print(v, object_names); }
  std::string print_atom(AtomId a) const;
  std::string print_lit(Lit l) const;  // "In(a, storage) = true"
  ValueId entity(ir::ObjectId o) const { return object_values[o.index()]; }

 private:
  struct Builder;  // the constructor's steps (task.cc)
  struct CallKey {
    uint32_t builtin;
    uint64_t version;
    std::vector<ValueId> args;
    bool operator==(const CallKey& o) const {
      return builtin == o.builtin && version == o.version && args == o.args;
    }
  };
  struct CallKeyHash {
    size_t operator()(const CallKey& k) const;
  };
  struct Memos {
    std::unordered_map<CallKey, CallResult, CallKeyHash> calls;
    uint64_t world_calls = 0;
    std::vector<std::pair<uint64_t, ValueId>> tests;  // by atom: (version + 1, value)
    std::vector<ValueId> objects;                     // by TypeId
  } memo_;
  // For has_type without walking the hierarchy: each entity value's declared
  // type (by ValueId; invalid for other values) and the subtype relation.
  struct Types {
    std::vector<ir::TypeId> entity;
    std::vector<bool> subtype;  // [sub * entity types + super]
  } types_;
  // What operators write, for is_static.
  struct Writes {
    std::vector<bool> fluent_static;  // by FluentId: no operator touches the fluent at all
    std::vector<int8_t> atom_static;  // by AtomId: -1 undecided, 0, 1
    // The targets and side effects of every operator, by fluent, with the operator.
    std::vector<std::vector<std::pair<const ir::Operator*, const ir::Literal*>>> writers;
  } writes_;
};

}  // namespace hpn::planner
