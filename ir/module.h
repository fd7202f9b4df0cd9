// The compiled module: what the planner interprets.
//
// A Module holds one domain and, optionally, one problem, fully resolved:
// names are SymbolIds, references are strong ids, every expression is typed,
// and every node keeps its SourceLoc. Operators are schemas whose variables
// live in numbered slots (parameters first), so evaluation is array indexing.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ir/builtin.h"
#include "ir/ids.h"
#include "ir/source_loc.h"
#include "ir/symbols.h"
#include "ir/types.h"

namespace hpn::ir {

enum class ExprKind : uint8_t {
  kVar,     // ref = slot
  kBool,    // i = 0/1
  kInt,     // i
  kReal,    // r
  kString,  // s
  kNothing,
  kObject,      // ref = ObjectId
  kRegion,      // ref = RegionId (a named region of the problem's world)
  kUnresolved,  // ref = SymbolId: a name the problem must supply (domain compiled alone)
  kStart,       // the world state at planning time
  kGoal,        // the goal being regressed
  kHome,        // the robot's home pose
  kCall,        // ref = BuiltinId, kids = arguments
  kObjects,     // ref = TypeId: all objects of the type, in declaration order
  kSetLit,      // kids = elements
  kCandidates,  // kids = candidates of an `exists` (flattened, nothing skipped)
  kCompr,       // ref = FluentId, i = 0 goal / 1 start; kids = [elem, args..., value, cond?]
  kBind,        // a fresh pattern variable of a comprehension: ref = slot
  kUnion,
  kDiff,
  kIn,
  kNotIn,
  kAnd,
  kOr,
  kNot,
  kEq,
  kNe,
  kLt,
  kLe,
  kGt,
  kGe,
  kAdd,
  kSub,
  kMul,
  kDiv,
  kNeg,
};

const char* expr_kind_name(ExprKind k);

struct Expr {
  ExprKind kind = ExprKind::kNothing;
  TypeRef type;
  SourceLoc loc;
  int64_t i = 0;
  double r = 0;
  uint32_t ref = 0;
  std::string s;
  std::vector<Expr> kids;

  bool compr_has_cond(size_t arity) const { return kids.size() == arity + 3; }
};

struct Literal {
  FluentId fluent;
  std::vector<Expr> args;
  Expr value;
  SourceLoc loc;
};

enum class SlotKind : uint8_t { kParam, kDefine, kExists, kQuantifier, kPattern };

struct Slot {
  SymbolId name;
  TypeRef type;
  SlotKind kind = SlotKind::kParam;
  SourceLoc loc;
};

enum class ClauseKind : uint8_t {
  kDefine,        // slot = expr
  kExists,        // slot in expr (branching)
  kPre,           // level: lit
  kPreForall,     // level: forall slot in expr. lit
  kEffect,        // lit, when `when` holds (empty: always)
  kEffectForall,  // forall slot: slot's type. lit
  kPrim,          // prim name(args); prim_builtin valid when registered
  kCost,          // expr
};

struct Clause {
  ClauseKind kind = ClauseKind::kDefine;
  SourceLoc loc;
  uint32_t level = 0;
  SlotId slot;
  Expr expr;
  Literal lit;
  SymbolId prim;
  SourceLoc prim_loc;      // the primitive's name
  BuiltinId prim_builtin;  // bound only for a problem with a world
  std::vector<Expr> args;
  // kEffect: a conditional effect (PDDL's `when`), which happens when these
  // literals hold in the state the step is applied in.
  std::vector<Literal> when;
  // kPre: a condition of the target's conditional effect rather than of the
  // step (the step achieves its target only where it holds). These come after
  // every other precondition of the operator.
  bool when_target = false;
};

struct Operator {
  SymbolId name;
  SourceLoc loc;
  std::vector<Slot> slots;
  uint32_t num_params = 0;
  Literal target;
  std::vector<Clause> clauses;
  std::vector<uint32_t> levels;  // distinct precondition levels, ascending
  bool has_prim = false;         // false: definitional (prim none)
  // A PDDL action of too many effects for one operator per effect
  // (frontend/pddl_translate.cc, emit_wide): its side effects have no
  // sibling that targets them, so grounding finds it for any of its effects
  // (Instantiator::instances_by_effect) and regression for its target only.
  bool wide = false;

  uint32_t max_level() const { return levels.empty() ? 0 : levels.back(); }
};

struct Param {
  SymbolId name;
  TypeRef type;
};

struct Fluent {
  SymbolId name;
  std::vector<Param> params;
  TypeRef value;
  bool computed = false;
  BuiltinId test;
  SourceLoc loc;
  bool derived = false;  // its atoms hold by the problem's axioms, not by effects or init
};

// A ground rule of a derived fluent (PDDL's :derived): `head` holds where
// every literal of `body` does; the rules are applied to a fixpoint stratum
// by stratum, ascending (a body negates only fluents of lower strata).
struct Axiom {
  Literal head;
  std::vector<Literal> body;
  uint32_t stratum = 0;
};

struct Conflict {
  std::vector<Literal> lits;
  bool has_when = false;
  Expr when;
  std::vector<Slot> slots;
  SourceLoc loc;
};

struct EntityType {
  SymbolId name;
  TypeId parent;
  SourceLoc loc;
};

struct Object {
  SymbolId name;
  TypeId type;
  SourceLoc loc;
};

struct Point {
  double x = 0, y = 0;
};
struct Pose {
  double x = 0, y = 0, theta = 0;
};
struct Polygon {
  std::vector<Point> pts;
  SourceLoc loc;
};
struct NamedRegion {
  SymbolId name;
  Polygon area;
  SourceLoc loc;
};
// A prior pose of an uncertain body (BELIEF.md): where it may be, how likely.
struct PriorPose {
  Pose pose;
  double p = 0;
  SourceLoc loc;
};
struct Body {
  ObjectId object;
  Polygon shape;                 // around its own origin
  Pose pose;                     // known exactly; the mean of a Gaussian; a discrete prior's first pose
  double sigma = 0;              // > 0: a Gaussian pose, this standard deviation in x and in y
  std::vector<PriorPose> prior;  // non-empty: a discrete prior over these poses
  SourceLoc loc;
  bool uncertain() const { return sigma > 0 || !prior.empty(); }
};

// The robot's sensor and what the goal must be believed with (BELIEF.md;
// the defaults are its defaults).
struct BeliefSpec {
  double range = 2.0;
  double noise = 0.01;
  double miss = 0;
  double grasp_tolerance = 0.02;
  double confidence = 0.95;
};

struct WorldSpec {
  bool present = false;
  SourceLoc loc;
  bool has_workspace = false;
  Polygon workspace;
  bool has_robot = false;
  Polygon robot_shape;
  Pose robot_pose;
  bool has_home = false;
  Pose home;
  SourceLoc home_loc;  // the `home` line, else the `robot` line: where the start pose was written
  std::vector<NamedRegion> regions;  // indexed by RegionId
  std::vector<Polygon> obstacles;
  std::vector<Body> bodies;
  BeliefSpec belief;
  // Some body's pose is uncertain: the world keeps a belief beside the truth.
  bool uncertain() const {
    for (const auto& b : bodies)
      if (b.uncertain()) return true;
    return false;
  }
};

struct Problem {
  bool present = false;
  SymbolId name;
  SymbolId domain;
  SourceLoc loc;
  std::vector<Object> objects;  // indexed by ObjectId
  WorldSpec world;
  std::vector<Literal> init;  // ground
  std::vector<Literal> goal;  // ground, in the order written
  std::vector<Axiom> axioms;  // ground, ascending by stratum
};

struct Module {
  SymbolTable symbols;
  TypeTable types;
  SymbolId domain_name;
  SourceLoc domain_loc;
  std::vector<EntityType> entity_types;  // indexed by TypeId
  std::vector<Fluent> fluents;           // indexed by FluentId
  std::vector<Conflict> conflicts;
  std::vector<Operator> operators;   // indexed by OperatorId
  std::vector<BuiltinSig> builtins;  // the registry, indexed by BuiltinId
  Problem problem;
  // Every side effect of an operator is also the target of an operator with
  // the same preconditions (true of PDDL translations, but for the side
  // effects of a wide operator, Operator::wide). Then regression
  // through targets alone reaches every literal that side effects could, and
  // relaxed reachability and mutexes computed over target achievers are sound.
  bool effects_mirrored = false;
  // When one instance gives an atom two values: PDDL's rule (the atom holds
  // afterwards: an add wins over a delete) rather than the .hpn rule (the
  // target wins, then the later side effect), docs/language.md section 6.
  bool adds_win = false;
  // Some operator has a conditional effect (ir::Clause::when), which the
  // regression search handles soundly but not completely (docs/pddl.md).
  bool conditional = false;
  // Regression cannot achieve a derived fluent, nor always keep a
  // conditional effect off: its "no plan" is decided forward.
  // So is one with a wide operator (Operator::wide), whose side effects
  // regression cannot achieve.
  bool wide = false;
  bool regression_incomplete() const { return conditional || wide || !problem.axioms.empty(); }

  const std::string& name(SymbolId s) const { return symbols.name(s); }
  TypeHierarchy hierarchy() const;
  std::vector<std::string> entity_names() const;
  std::string type_name(TypeRef t) const;
  const Fluent& fluent(FluentId f) const { return fluents[f.index()]; }
  const Operator& op(OperatorId o) const { return operators[o.index()]; }
};

}  // namespace hpn::ir
