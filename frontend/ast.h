// The abstract syntax tree of .hpn files, as the parser builds it: plain
// structs with a source location on every node and names still as text.
// Lowering (lower.h) resolves and type-checks it into ir::Module.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ir/source_loc.h"

namespace hpn::frontend::ast {

using Loc = ir::SourceLoc;

enum class ExprKind : uint8_t {
  kName,
  kBool,
  kInt,
  kReal,
  kString,
  kNothing,
  kStart,
  kGoal,
  kHome,
  kCall,        // name(args)
  kObjects,     // objects(Type): name = type
  kSetLit,      // { a, b }
  kCandidates,  // the braced list that is the whole expression of an `exists`
  kCompr,       // { elem for F(args) = V in goal|start if cond }
  kBinary,
  kUnary,
};

enum class BinOp : uint8_t { kOr, kAnd, kEq, kNe, kLt, kLe, kGt, kGe, kIn, kNotIn, kAdd, kSub, kMul, kDiv };
enum class UnOp : uint8_t { kNot, kNeg };

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  ExprKind kind = ExprKind::kNothing;
  Loc loc;
  std::string name;  // kName, kCall, kObjects, kCompr (fluent)
  Loc name_loc;
  int64_t ival = 0;
  double rval = 0;
  bool bval = false;
  BinOp bin = BinOp::kAdd;
  UnOp un = UnOp::kNot;
  std::vector<ExprPtr> kids;  // call args, set elements, operands
  // Comprehensions only:
  ExprPtr elem;
  std::vector<ExprPtr> pattern_args;
  ExprPtr pattern_value;  // null: `= true`
  bool from_start = false;
  ExprPtr cond;  // null: no `if`
};

struct Literal {
  Loc loc;
  std::string fluent;
  Loc fluent_loc;
  std::vector<ExprPtr> args;
  ExprPtr value;         // null: written without `= VALUE`
  bool negated = false;  // `not F(args)`
};

struct TypeExpr {
  enum Kind : uint8_t { kNamed, kSet, kSeq, kOptional } kind = kNamed;  // kSeq: built-in declarations only
  Loc loc;
  std::string name;
  std::unique_ptr<TypeExpr> elem;
};

struct TypeDecl {
  Loc loc;
  std::string name;
  std::string parent;  // empty: no parent
  Loc parent_loc;
};

struct ParamDecl {
  Loc loc;
  std::string name;
  TypeExpr type;
};

struct FluentDecl {
  Loc loc;
  std::string name;
  std::vector<ParamDecl> params;
  TypeExpr value;
  std::string test;  // empty: stored
  Loc test_loc;
  bool derived = false;  // only from PDDL's :derived (no .hpn syntax): by the problem's axioms
};

// `builtin KIND NAME(params): RESULT`: an external built-in's signature
// (docs/extending.md); KIND is test, function, suggester or primitive, and a
// primitive has no result.
struct BuiltinDecl {
  Loc loc;  // the name
  std::string name;
  std::string kind;
  Loc kind_loc;
  std::vector<ParamDecl> params;
  bool has_result = false;
  TypeExpr result;
  Loc decl_loc;  // the whole declaration
};

struct ConflictDecl {
  Loc loc;
  std::vector<Literal> lits;
  ExprPtr when;
};

enum class ClauseKind : uint8_t { kDefine, kExists, kPre, kEffect, kPrim, kCost };

struct Clause {
  ClauseKind kind = ClauseKind::kDefine;
  Loc loc;
  std::string var;  // define/exists variable, or the forall variable
  Loc var_loc;
  ExprPtr expr;  // define/exists/cost expression, or the forall set
  int64_t level = 0;
  Loc level_loc;
  bool forall = false;
  TypeExpr forall_type;  // effect forall X: TYPE
  Literal lit;
  std::string prim;  // empty: prim none
  Loc prim_loc;
  std::vector<ExprPtr> args;
  // Only from PDDL's `when` (no .hpn syntax): an effect's conditions, and a
  // precondition that is a condition of the target (ir::Clause).
  std::vector<Literal> when;
  bool when_target = false;
};

struct OperatorDecl {
  Loc loc;
  std::string name;
  Loc name_loc;
  std::vector<ParamDecl> params;
  Literal target;
  std::vector<Clause> clauses;
  bool wide = false;  // PDDL only: ir::Operator::wide
};

struct Import {
  Loc loc;  // the whole statement
  std::string path;
  Loc path_loc;  // the path's string
};

struct Domain {
  Loc loc;
  std::string name;
  Loc name_loc;
  std::vector<Import> imports;
  std::vector<TypeDecl> types;
  std::vector<FluentDecl> fluents;
  std::vector<BuiltinDecl> builtins;
  std::vector<ConflictDecl> conflicts;
  std::vector<OperatorDecl> operators;
};

struct Number {
  double value = 0;
  Loc loc;
  bool out_of_range = false;  // already reported by the lexer: no further check of it
};

struct PointExpr {
  Number x, y;
  Loc loc;
};

struct PoseExpr {
  Number x, y, theta;
  bool has_theta = false;
  Loc loc;
};

// rect(x0, y0, x1, y1), box(w, h) or polygon((x, y), ...)
struct ShapeExpr {
  enum Kind : uint8_t { kRect, kBox, kPolygon } kind = kRect;
  Loc loc;
  std::vector<Number> nums;  // rect: 4, box: 2
  std::vector<PointExpr> points;
};

// One pose of a discrete prior, `POSE: P` (BELIEF.md section 1).
struct PriorPose {
  PoseExpr pose;
  Number p;
};

// One statement of a world block. The uncertain forms of BELIEF.md: a body
// `at POSE sigma S` (has_sigma) or `at {POSE: P, ...}` (prior non-empty);
// `sensor` with its settings (`range`, `noise`, `miss`, each at most once),
// `grasp tolerance T` and `confidence C` (one number each, in settings).
struct WorldItem {
  enum Kind : uint8_t {
    kWorkspace,
    kRobot,
    kHome,
    kRegion,
    kObstacle,
    kBody,
    kSensor,
    kGraspTolerance,
    kConfidence
  } kind = kWorkspace;
  Loc loc;
  std::string name;  // region name or body object
  Loc name_loc;
  ShapeExpr shape;
  PoseExpr pose;
  bool has_sigma = false;
  Number sigma;
  Loc prior_loc;
  std::vector<PriorPose> prior;
  std::vector<std::pair<std::string, Number>> settings;
};

struct ObjectDecl {
  Loc loc;
  std::vector<std::pair<std::string, Loc>> names;
  TypeExpr type;
};

// A ground rule of a derived predicate (PDDL's :derived; no .hpn syntax):
// `head` holds where every literal of `body` does, computed stratum by stratum.
struct Axiom {
  Loc loc;
  Literal head;
  std::vector<Literal> body;
  uint32_t stratum = 0;
};

struct Problem {
  Loc loc;
  std::string name;
  Loc name_loc;
  std::string domain;
  Loc domain_loc;
  std::vector<ObjectDecl> objects;
  bool has_world = false;
  Loc world_loc;
  std::vector<WorldItem> world;
  std::vector<Literal> init;
  std::vector<Literal> goal;
  std::vector<Axiom> axioms;
};

struct File {
  enum Kind : uint8_t { kUnknown, kDomain, kProblem } kind = kUnknown;
  uint32_t file = 0;
  int pddl = -1;  // index of the PDDL source this file is translated from, if any
  Domain domain;
  Problem problem;
};

}  // namespace hpn::frontend::ast
