// `hpn validate DOMAIN PROBLEM PLAN`: checks a plan in the IPC format (one
// `(action arg ...)` per line, `;` comments) and reports the first illegal
// step and why, or that the goal is unmet. For a PDDL domain the actions are
// simulated as PDDL says (ground atoms; deletes, then adds), independently of
// the operators hpn plans with; for a .hpn domain each step is matched to an
// operator by its primitive and checked in the symbolic world.
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "cli/commands.h"
#include "frontend/compile.h"
#include "frontend/pddl.h"
#include "planner/instantiate.h"
#include "planner/symbolic_world.h"
#include "planner/task.h"

namespace hpn::cli {
namespace {

struct Step {
  int line = 0;
  std::string text;
  std::string name;
  std::vector<std::string> args;
};

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool read_plan(const std::string& path, std::vector<Step>* out, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": error: cannot read the plan";
    return false;
  }
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::string body = line.substr(0, line.find(';'));
    size_t open = body.find('(');
    if (body.find_first_not_of(" \t\r") == std::string::npos) continue;
    size_t close = body.rfind(')');
    if (open == std::string::npos || close == std::string::npos || close < open) {
      *error = path + ":" + std::to_string(n) + ": error: expected '(action arg ...)'";
      return false;
    }
    std::istringstream words(body.substr(open + 1, close - open - 1));
    Step s;
    s.line = n;
    s.text = body.substr(open, close - open + 1);
    words >> s.name;
    for (std::string w; words >> w;) s.args.push_back(lower(w));
    s.name = lower(s.name);
    if (s.name.empty()) {
      *error = path + ":" + std::to_string(n) + ": error: a step without an action";
      return false;
    }
    out->push_back(std::move(s));
  }
  return true;
}

std::string atom_text(const frontend::pddl::Atom& a, const std::map<std::string, std::string>& b) {
  std::string s = "(" + a.pred;
  for (const auto& t : a.args) s += " " + (t.var ? b.at(t.name) : t.name);
  return s + ")";
}

int validate_pddl(const frontend::pddl::Domain& d, const frontend::pddl::Problem& p,
                  const std::vector<Step>& plan, const std::string& plan_path) {
  using namespace frontend::pddl;
  std::map<std::string, std::string> parent{{"object", ""}};
  for (const auto& t : d.types) parent[t.name] = t.type;
  std::map<std::string, std::string> type_of;
  for (const auto& o : d.constants) type_of[o.name] = o.type;
  for (const auto& o : p.objects) type_of[o.name] = o.type;
  auto is_a = [&](std::string t, const std::string& want) {
    for (int guard = 0; guard < 1000 && !t.empty(); ++guard) {
      if (t == want) return true;
      t = parent.count(t) ? parent[t] : "";
    }
    return want == "object";
  };
  std::set<std::string> state;
  std::map<std::string, std::string> none;
  for (const auto& a : p.init) state.insert(atom_text(a, none));
  double cost = 0;
  for (size_t i = 0; i < plan.size(); ++i) {
    const Step& s = plan[i];
    std::string where =
        plan_path + ":" + std::to_string(s.line) + ": step " + std::to_string(i + 1) + " " + s.text;
    const Action* act = nullptr;
    for (const auto& a : d.actions) {
      if (a.name == s.name) act = &a;
    }
    if (!act) {
      std::cerr << where << ": no action '" << s.name << "' in domain " << d.name << "\n";
      return kExitInputError;
    }
    if (act->params.size() != s.args.size()) {
      std::cerr << where << ": '" << s.name << "' takes " << act->params.size() << " arguments, not "
                << s.args.size() << "\n";
      return kExitInputError;
    }
    std::map<std::string, std::string> b;
    for (size_t k = 0; k < s.args.size(); ++k) {
      if (!type_of.count(s.args[k])) {
        std::cerr << where << ": unknown object '" << s.args[k] << "'\n";
        return kExitInputError;
      }
      if (!is_a(type_of[s.args[k]], act->params[k].type)) {
        std::cerr << where << ": '" << s.args[k] << "' is not a " << act->params[k].type << "\n";
        return kExitInputError;
      }
      b[act->params[k].name] = s.args[k];
    }
    for (const auto& l : act->pre) {
      if (l.equality) {
        auto val = [&](const Term& t) { return t.var ? b.at(t.name) : t.name; };
        bool eq = val(l.atom.args[0]) == val(l.atom.args[1]);
        if (eq == l.negated) {
          std::cerr << where << ": precondition " << (l.negated ? "(not (= " : "(= ") << val(l.atom.args[0])
                    << " " << val(l.atom.args[1]) << (l.negated ? "))" : ")") << " does not hold\n";
          return kExitInputError;
        }
        continue;
      }
      std::string t = atom_text(l.atom, b);
      if (state.count(t) == l.negated) {
        std::cerr << where << ": precondition " << (l.negated ? "(not " + t + ")" : t) << " does not hold\n";
        return kExitInputError;
      }
    }
    for (const auto& l : act->eff) {
      if (l.negated) state.erase(atom_text(l.atom, b));
    }
    for (const auto& l : act->eff) {
      if (!l.negated) state.insert(atom_text(l.atom, b));
    }
    cost += d.action_costs ? act->cost : 1;
  }
  for (const auto& l : p.goal) {
    std::string t = atom_text(l.atom, none);
    if (state.count(t) == l.negated) {
      std::cerr << plan_path << ": the goal " << (l.negated ? "(not " + t + ")" : t)
                << " does not hold after " << plan.size() << " steps\n";
      return kExitInputError;
    }
  }
  std::cout << "valid plan: " << plan.size() << " steps, cost " << cost << "\n";
  return kExitOk;
}

int validate_hpn(const ir::Module& m, const std::vector<Step>& plan, const std::string& plan_path) {
  planner::Task task(m);
  planner::SymbolicWorld world;
  planner::Instantiator inst(task, world, nullptr);
  std::map<std::string, planner::ValueId> objects;
  for (size_t i = 0; i < m.problem.objects.size(); ++i)
    objects[lower(m.name(m.problem.objects[i].name))] = task.object_values[i];
  planner::Goal empty;
  for (size_t i = 0; i < plan.size(); ++i) {
    const Step& s = plan[i];
    std::string where =
        plan_path + ":" + std::to_string(s.line) + ": step " + std::to_string(i + 1) + " " + s.text;
    std::vector<planner::ValueId> args;
    for (const auto& a : s.args) {
      if (!objects.count(a)) {
        std::cerr << where << ": unknown object '" << a << "'\n";
        return kExitInputError;
      }
      args.push_back(objects[a]);
    }
    // The operators with this primitive whose slots its arguments determine.
    std::string why = "no operator has the primitive '" + s.name + "'";
    bool done = false;
    for (size_t o = 0; o < m.operators.size() && !done; ++o) {
      const ir::Operator& op = m.operators[o];
      for (const auto& c : op.clauses) {
        if (c.kind != ir::ClauseKind::kPrim || lower(m.name(c.prim)) != s.name ||
            c.args.size() != args.size())
          continue;
        std::vector<planner::ValueId> env(op.slots.size(), planner::kNoValue);
        bool direct = true;
        for (size_t k = 0; k < c.args.size() && direct; ++k) {
          direct =
              c.args[k].kind == ir::ExprKind::kVar && task.has_type(args[k], op.slots[c.args[k].ref].type);
          if (direct) env[c.args[k].ref] = args[k];
        }
        planner::StepInstance si;
        if (!direct || !inst.rebuild(ir::OperatorId(static_cast<uint32_t>(o)), env, empty, &si)) continue;
        planner::ExecResult r = world.execute(si, task);
        if (!r.ok) {
          why = r.reason;
          continue;
        }
        inst.apply_effects(si);
        done = true;
        break;
      }
    }
    if (!done) {
      std::cerr << where << ": " << why << "\n";
      return kExitInputError;
    }
  }
  for (planner::Lit l : task.goal) {
    if (!task.holds(l, world)) {
      std::cerr << plan_path << ": the goal " << task.print_lit(l) << " does not hold after " << plan.size()
                << " steps\n";
      return kExitInputError;
    }
  }
  std::cout << "valid plan: " << plan.size() << " steps\n";
  return kExitOk;
}

}  // namespace

int run_validate(const Context& ctx, const ValidateOptions& o) {
  std::vector<Step> plan;
  std::string error;
  if (!read_plan(o.plan, &plan, &error)) {
    std::cerr << error << "\n";
    return kExitInputError;
  }
  frontend::Compilation c(ctx.stdlib_dir);
  if (!c.compile(o.domain, o.problem)) {
    c.diags().sort();
    std::cerr << c.diags().render_text(c.sources());
    return kExitInputError;
  }
  if (c.pddl_domain() && c.pddl_problem())
    return validate_pddl(*c.pddl_domain(), *c.pddl_problem(), plan, o.plan);
  if (c.module().problem.world.present) {
    std::cerr << o.problem << ": error: validate checks symbolic problems; this one has a world\n";
    return kExitInputError;
  }
  return validate_hpn(c.module(), plan, o.plan);
}

}  // namespace hpn::cli
