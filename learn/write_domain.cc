// A learned domain as .hpn text (learner.h): types, fluents with the
// signatures the data showed, and for each learned operator one .hpn
// operator per effect, with that effect as its target and the others as
// side effects (as the PDDL translation does), so that regression can reach
// every literal a primitive changes.
#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include "learn/learner.h"

namespace hpn::learn {
namespace {

// A recorded name as a .hpn identifier: PDDL's `at-robby` is `at_robby`, a
// reserved word or a problem's statement word gets a `_` after it.
std::string id(const std::string& name) {
  static const std::set<std::string> reserved{
      "domain",    "problem", "for",      "import", "type",   "fluent", "test",      "operator",
      "achieves",  "define",  "exists",   "in",     "pre",    "effect", "forall",    "prim",
      "none",      "cost",    "conflict", "when",   "and",    "or",     "not",       "true",
      "false",     "nothing", "goal",     "start",  "home",   "init",   "world",     "objects",
      "object",    "bool",    "int",      "real",   "region", "pose",   "path",      "set",
      "workspace", "robot",   "obstacle", "body",   "sensor", "grasp",  "confidence"};
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "x" + out;
  if (reserved.count(out)) out += "_";
  return out;
}

std::string camel(const std::string& s) {
  std::string out;
  bool up = true;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) {
      up = true;
      continue;
    }
    out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    up = false;
  }
  return out.empty() ? "Op" : out;
}

// Variable names: the type's initial, upper-cased, and the variable's number.
std::vector<std::string> var_names(const LearnedOperator& op) {
  std::vector<std::string> out;
  for (size_t v = 0; v < op.types.size(); ++v) {
    char c = op.types[v].empty()
                 ? 'X'
                 : static_cast<char>(std::toupper(static_cast<unsigned char>(op.types[v][0])));
    if (!std::isalpha(static_cast<unsigned char>(c))) c = 'X';
    out.push_back(std::string(1, c) + std::to_string(v + 1));
  }
  return out;
}

std::string literal(const LiftedLiteral& l, const std::vector<std::string>& names) {
  std::string s = id(l.fluent) + "(";
  for (size_t i = 0; i < l.args.size(); ++i) s += (i ? ", " : "") + names[l.args[i]];
  s += ")";
  if (l.var >= 0) return s + " = " + names[l.var];
  if (l.value == "true") return s;
  return s + " = " + l.value;
}

// The variables a literal names, in order.
std::vector<int> vars_of(const LiftedLiteral& l) {
  std::vector<int> v = l.args;
  if (l.var >= 0) v.push_back(l.var);
  return v;
}

void write_operator(std::ostream& out, const LearnedOperator& op, size_t target, const std::string& name) {
  const std::vector<std::string> names = var_names(op);
  const LiftedLiteral& t = op.effects[target];
  std::vector<int> params;
  for (int v : vars_of(t)) {
    if (std::find(params.begin(), params.end(), v) == params.end()) params.push_back(v);
  }
  out << "operator " << name;
  if (!params.empty()) {
    out << "(";
    for (size_t i = 0; i < params.size(); ++i)
      out << (i ? ", " : "") << names[params[i]] << ": " << id(op.types[params[i]]);
    out << ")";
  }
  out << "\n  achieves " << literal(t, names) << "\n{\n";
  // The other variables, each distinct from the earlier ones of its type
  // (a transition's objects are distinct by construction).
  std::vector<int> bound = params;
  for (size_t v = 0; v < op.types.size(); ++v) {
    if (std::find(bound.begin(), bound.end(), static_cast<int>(v)) != bound.end()) continue;
    out << "  exists " << names[v] << " in objects(" << id(op.types[v]) << ")";
    std::vector<std::string> others;
    for (int b : bound) {
      if (op.types[b] == op.types[v]) others.push_back(names[b]);
    }
    if (!others.empty()) {
      out << " - {";
      for (size_t i = 0; i < others.size(); ++i) out << (i ? ", " : "") << others[i];
      out << "}";
    }
    out << "\n";
    bound.push_back(static_cast<int>(v));
  }
  for (size_t k = 0; k < op.pre.size(); ++k) {
    uint32_t level = k < op.pre_levels.size() ? op.pre_levels[k] : 0;
    out << "  pre" << (level ? " " + std::to_string(level) : "") << ": " << literal(op.pre[k], names) << "\n";
  }
  for (size_t e = 0; e < op.effects.size(); ++e) {
    if (e != target) out << "  effect " << literal(op.effects[e], names) << "\n";
  }
  out << "  prim " << id(op.prim) << "(";
  for (size_t i = 0; i < op.prim_args.size(); ++i) out << (i ? ", " : "") << names[op.prim_args[i]];
  out << ")\n}\n";
}

void write_conflict(std::ostream& out, const LearnedConflict& c) {
  LearnedOperator vars;
  vars.types = c.types;
  const std::vector<std::string> names = var_names(vars);
  out << "conflict " << literal(c.a, names) << ", " << literal(c.b, names);
  for (size_t i = 0; i < c.distinct.size(); ++i)
    out << (i ? " or " : " when ") << names[c.distinct[i].first] << " != " << names[c.distinct[i].second];
  out << "\n";
}

}  // namespace

std::string write_domain(const LearnedDomain& d) {
  std::ostringstream out;
  out << "# Learned by `hpn learn` from " << d.transitions << " recorded transitions";
  if (d.held_out) out << " (" << d.held_out << " held out, " << d.held_out_covered << " of them explained)";
  out << ",\n# in";
  for (const auto& f : d.files) {
    auto slash = f.find_last_of('/');
    out << " " << (slash == std::string::npos ? f : f.substr(slash + 1));
  }
  out << ".\n";
  if (d.refusals)
    out << "# Of " << d.refusals << " refused steps recorded, " << d.refusals_admitted
        << " would be taken by these operators.\n";
  out << "domain " << id(d.name) << "\n\n";
  bool need_root = false;
  for (const auto& [f, s] : d.fluents) {
    for (const auto& p : s.params) need_root = need_root || p == d.root;
    need_root = need_root || s.value == d.root;
  }
  for (const auto& op : d.operators) {
    for (const auto& t : op.types) need_root = need_root || t == d.root;
  }
  for (const auto& c : d.conflicts) {
    for (const auto& t : c.types) need_root = need_root || t == d.root;
  }
  if (need_root) out << "type " << d.root << "\n";
  for (const auto& t : d.types) {
    const std::string& parent = d.type_parent.at(t);
    out << "type " << id(t);
    if (!parent.empty())
      out << " < " << id(parent);
    else if (need_root)
      out << " < " << d.root;
    out << "\n";
  }
  out << "\n";
  for (const auto& [name, s] : d.fluents) {
    out << "fluent " << id(name) << "(";
    for (size_t i = 0; i < s.params.size(); ++i)
      out << (i ? ", " : "") << "x" << i + 1 << ": " << id(s.params[i]);
    out << "): " << (s.value == "bool" ? s.value : id(s.value)) << (s.optional ? "?" : "") << "\n";
  }
  if (!d.conflicts.empty()) {
    out << "\n# Invariants: no recorded state has both, and every operator keeps them.\n";
    for (const auto& c : d.conflicts) write_conflict(out, c);
  }
  std::set<std::string> used;
  std::map<std::string, size_t> clusters_of;
  for (const auto& op : d.operators) {
    size_t cluster = op.effects.empty() ? clusters_of[op.prim] : clusters_of[op.prim]++;
    out << "\n# " << op.prim << ", cluster " << cluster + 1 << ": " << op.support << " transitions (";
    for (size_t k = 0; k < op.sources.size(); ++k) out << (k ? ", " : "") << op.sources[k];
    out << (op.support > op.sources.size() ? ", ...)" : ")");
    if (op.dropped || op.kept_by_refusal) {
      out << "; held-out transitions dropped " << op.dropped << " precondition"
          << (op.dropped == 1 ? "" : "s");
      if (op.kept_by_refusal) out << ", refused steps kept " << op.kept_by_refusal;
    }
    if (op.negatives)
      out << "; " << op.negatives << " precondition" << (op.negatives == 1 ? "" : "s")
          << " that must be false, for refused steps";
    out << "\n";
    for (size_t e = 0; e < op.effects.size(); ++e) {
      const LiftedLiteral& t = op.effects[e];
      std::string base = camel(op.prim) + (cluster ? std::to_string(cluster + 1) : "") +
                         (t.value == "false" ? "Not" : "") + camel(t.fluent) +
                         (t.value == "nothing" ? "Nothing" : "");
      std::string name = base;
      for (int k = 2; !used.insert(name).second; ++k) name = base + std::to_string(k);
      if (e) out << "\n";
      write_operator(out, op, e, name);
    }
  }
  return out.str();
}

}  // namespace hpn::learn
