// Learning a domain's operators from recorded transitions (records.h), as
// LOFT does (Silver et al., IROS 2021; docs/learning.md): each transition is
// lifted (its primitive's arguments, then the other objects its effects
// name, become variables), transitions of one primitive are clustered by
// their lifted effects, and a cluster's preconditions are the lifted
// literals that held before each of its training transitions. A held-out
// transition of the cluster drops the literals it lacks, unless that would
// admit a step the world refused. Fluents and their signatures are read off
// the data; types and objects come from the records' headers.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "learn/records.h"

namespace hpn::learn {

struct Signature {
  std::vector<std::string> params;  // a type per argument
  std::string value;                // "bool" or an entity type
  bool optional = false;            // takes `nothing` too
};

// A lifted literal: arguments are variable indices; the value is a
// variable (var >= 0) or the constant `value` ("true", "false", "nothing").
struct LiftedLiteral {
  std::string fluent;
  std::vector<int> args;
  int var = -1;
  std::string value;
  bool operator<(const LiftedLiteral& o) const {
    if (fluent != o.fluent) return fluent < o.fluent;
    if (args != o.args) return args < o.args;
    if (var != o.var) return var < o.var;
    return value < o.value;
  }
  bool operator==(const LiftedLiteral& o) const {
    return fluent == o.fluent && args == o.args && var == o.var && value == o.value;
  }
};

struct LearnedOperator {
  std::string prim;
  std::vector<int> prim_args;      // variables
  std::vector<std::string> types;  // of each variable
  std::vector<LiftedLiteral> pre, effects;
  std::vector<uint32_t> pre_levels;  // each precondition's level (empty: all 0)
  size_t support = 0;                // training transitions of its cluster
  std::vector<std::string> sources;  // FILE:LINE of the first few
  size_t dropped = 0;                // preconditions the held-out ones dropped
  size_t kept_by_refusal = 0;        // drops a refused step vetoed
  size_t negatives = 0;              // preconditions `= false` refused steps called for
};

// A learned invariant, written as a `conflict`: no state has both literals
// (their variables bound alike, and `distinct` pairs to different objects).
struct LearnedConflict {
  LiftedLiteral a, b;
  std::vector<std::string> types;             // of each variable
  std::vector<std::pair<int, int>> distinct;  // `when X != Y`
};

struct LearnSettings {
  std::string name;       // the domain's; empty: the recorded one's + "_learned"
  size_t holdout = 5;     // every Nth transition is held out (0: none)
  bool conflicts = true;  // learn invariants (invariants.h)
  bool levels = false;    // propose abstraction levels (learner.cc, propose_levels)
};

struct LearnedDomain {
  std::string name;
  std::vector<std::string> types;
  std::map<std::string, std::string> type_parent;
  std::string root;  // the type above unrelated roots, declared where used (types.h)
  std::map<std::string, Signature> fluents;
  std::vector<LearnedOperator> operators;  // by primitive, then by support, descending
  std::vector<LearnedConflict> conflicts;
  size_t transitions = 0, held_out = 0, held_out_covered = 0, refusals = 0, refusals_admitted = 0;
  std::vector<std::string> files;
};

// Fails (with *error) only on data no domain can explain: a fluent seen
// with two arities, or as a bool and as an entity.
bool learn_domain(const Records& r, const LearnSettings& s, LearnedDomain* out, std::string* error);

// The domain as .hpn text in `hpn fmt`'s layout, with a comment on each
// operator saying which transitions it came from.
std::string write_domain(const LearnedDomain& d);

}  // namespace hpn::learn
