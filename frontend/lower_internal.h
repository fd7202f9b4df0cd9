// Internal to lowering: the Lowerer's state, shared by lower.cc (declarations
// and problems) and lower_expr.cc (expressions, literals, types).
#pragma once
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "frontend/lower.h"
#include "ir/deadline.h"

namespace hpn::frontend {

// What a global name denotes. Types, fluents, objects, regions and built-ins
// share one namespace.
struct GlobalName {
  enum Kind : uint8_t { kType, kFluent, kBuiltin, kObject, kRegion } kind;
  uint32_t index;
  ir::SourceLoc loc;
};

// The variables visible while lowering one operator, conflict or problem.
struct Scope {
  enum Mode : uint8_t { kOperator, kConflict, kProblem } mode = kOperator;
  std::vector<ir::Slot>* slots = nullptr;
  std::unordered_map<std::string, uint32_t> visible;      // name -> slot
  std::unordered_map<std::string, uint32_t> bound_later;  // define/exists name -> line
  const char* what = "operator";                          // for messages
};

class Lowerer {
 public:
  Lowerer(const LowerInput& in, DiagEngine& diags, ir::Module& m);
  bool run();

  // lower_expr.cc
  ir::TypeRef lower_type(const ast::TypeExpr& t);
  ir::Expr lower_expr(const ast::Expr& e, Scope& s);
  ir::Literal lower_literal(const ast::Literal& l, Scope& s);
  ir::TypeRef elem_type(ir::TypeRef collection);
  ir::TypeRef entity_type(uint32_t type);
  bool mentions_unknown(ir::TypeRef t) const;

 private:
  // lower.cc
  void declare(const std::string& name, GlobalName g);
  void collect_types();
  void collect_fluents();
  void collect_builtins();  // lower_builtins.cc
  void collect_problem_names();
  void lower_conflicts();
  void lower_operators();
  void lower_operator(const ast::OperatorDecl& od);
  void lower_clause(const ast::Clause& c, ir::Operator& op, Scope& s, bool* seen_prim, bool* seen_cost);
  void lower_pre(const ast::Clause& c, ir::Operator& op, Scope& s, ir::Clause* out);
  bool lower_prim(const ast::Clause& c, ir::Operator& op, Scope& s, ir::Clause* out);
  void lower_quantified(const ast::Clause& c, ir::TypeRef type, Scope& s, ir::Clause* out);
  void lower_problem();
  void bind_primitives(bool declared_only);
  void check_world_uses();
  void lower_world();
  void lower_uncertainty(const ast::WorldItem& item,
                         const std::function<ir::Pose(const ast::PoseExpr&)>& pose, ir::Body* b);
  void lower_settings(const ast::WorldItem& item, ir::BeliefSpec* spec);
  ir::Polygon lower_area(const ast::ShapeExpr& s);
  void check_polygon(const ir::Polygon& p, ir::SourceLoc loc, const std::string& what);
  void check_goal_consistency();
  void check_forall_effect(const ast::Clause& c, const ir::Clause& out);
  void check_initialisation(const std::set<uint32_t>& named_in_init, bool init_names_unknown);
  bool has_values(ir::TypeRef t) const;

  // lower_expr.cc
  ir::Expr lower_name(const ast::Expr& e, Scope& s);
  ir::Expr lower_call(const ast::Expr& e, Scope& s);
  ir::Expr lower_compr(const ast::Expr& e, Scope& s);
  ir::Expr lower_binary(const ast::Expr& e, Scope& s);
  void lower_set_op(bool add, const ir::Expr& a, const ir::Expr& b, ir::SourceLoc loc, ir::Expr* out);
  ir::Expr lower_candidates(const ast::Expr& e, Scope& s);
  ir::Expr lower_context(const ast::Expr& e, Scope& s);  // start, goal, home
  ir::Expr lower_objects(const ast::Expr& e);            // objects(T)
  ir::Expr lower_set_literal(const ast::Expr& e, Scope& s);
  ir::Expr lower_pattern(const ast::Expr& e, Scope& s, ir::TypeRef type, std::vector<std::string>* fresh);
  void check_assignable(ir::TypeRef from, ir::TypeRef to, ir::SourceLoc loc, const std::string& what);
  uint32_t add_slot(Scope& s, const std::string& name, ir::TypeRef type, ir::SlotKind kind,
                    ir::SourceLoc loc);
  ir::TypeRef parse_sig_type(const std::string& text);
  bool is_declared_builtin(const std::string& name) const;
  bool type_resolves(const ast::TypeExpr& t) const;
  std::vector<std::string> names_of(GlobalName::Kind k) const;
  std::vector<std::string> value_names(const Scope& s) const;
  std::string tname(ir::TypeRef t) const { return m_.type_name(t); }
  const GlobalName* global(const std::string& name) const;
  uint32_t line_of(ir::SourceLoc l) const;
  // Past in_.deadline: reported once (E0811); lowering stops. `often`: in a
  // loop over small items, where the clock is read now and then.
  bool out_of_time(const char* what, bool often = false);

 public:
  const LowerInput& in_;
  DiagEngine& diags_;
  ir::Module& m_;
  ir::Deadline deadline_;
  bool out_of_time_ = false;
  ir::TypeHierarchy th_;
  // Entity types whose ancestry is in error (an unknown parent, a cycle): they
  // lower to `unknown`, so uses of them are not checked against a guess.
  std::vector<bool> type_in_error_;
  std::unordered_map<std::string, GlobalName> globals_;
  std::unordered_map<std::string, uint32_t> operator_names_;  // -> line
  std::vector<std::vector<ir::TypeRef>> builtin_params_;
  std::vector<ir::TypeRef> builtin_results_;
  bool has_problem_ = false;
  bool sig_types_ = false;  // lowering a `builtin` declaration: seq<T>, state, goal and entity are types
  // Built-in calls and computed fluents the domain uses, recorded whether or
  // not there is a world; the world pass reports them for a symbolic problem.
  struct WorldUse {
    const char* what;
    std::string name;
    ir::SourceLoc loc;
    bool declared = false;  // a declared built-in: it runs outside the world
  };
  std::vector<WorldUse> world_uses_;
  // Shared scalar types.
  ir::TypeRef t_bool_, t_int_, t_real_, t_string_, t_region_, t_pose_, t_path_, t_state_, t_goal_, t_nothing_,
      t_unknown_;
  const SourceManager* sm_ = nullptr;
};

}  // namespace hpn::frontend
