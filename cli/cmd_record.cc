// `hpn record DOMAIN PROBLEM --steps N --seed S -o FILE.jsonl`: a random walk
// in a symbolic problem's world (planner/random_walk.h), written as JSON
// lines for `hpn learn` (docs/learning.md): a header with the problem's
// types and objects, then one line per transition with the primitive, its
// arguments, the stored literals that held before and after, and steps the
// world refused in the state before.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "driver/pipeline.h"
#include "planner/random_walk.h"

namespace hpn::cli {
namespace {

using json = nlohmann::ordered_json;

// A literal as [fluent, [args], value]: value true for a true bool, null for
// nothing, else the value's name.
json literal_json(planner::Task& t, planner::Lit l) {
  const planner::Atom& a = t.atoms.get(l.atom);
  json args = json::array();
  for (planner::ValueId v : a.args) args.push_back(t.print(v));
  json value = l.value == planner::kTrue      ? json(true)
               : l.value == planner::kNothing ? json(nullptr)
                                              : json(t.print(l.value));
  return json::array({t.module.name(t.module.fluent(a.fluent).name), args, value});
}

// Literals sorted by their text, so that a record does not depend on the
// order atoms were first met in.
json literals_json(planner::Task& t, const std::vector<planner::Lit>& lits) {
  std::vector<json> out;
  out.reserve(lits.size());
  for (planner::Lit l : lits) out.push_back(literal_json(t, l));
  std::sort(out.begin(), out.end(), [](const json& a, const json& b) { return a.dump() < b.dump(); });
  return json(out);
}

json names_json(planner::Task& t, const std::vector<planner::ValueId>& vs) {
  json out = json::array();
  for (planner::ValueId v : vs) out.push_back(t.print(v));
  return out;
}

json header_json(const ir::Module& m, const RecordOptions& o) {
  json types = json::array();
  for (const auto& ty : m.entity_types)
    types.push_back(
        json::array({m.name(ty.name), ty.parent.valid() ? json(m.name(m.entity_types[ty.parent.index()].name))
                                                        : json(nullptr)}));
  json objects = json::array();
  for (const auto& ob : m.problem.objects)
    objects.push_back(json::array({m.name(ob.name), m.name(m.entity_types[ob.type.index()].name)}));
  json regions = json::array();
  for (const auto& r : m.problem.world.regions) regions.push_back(m.name(r.name));
  return json{{"hpn_record", 1},
              {"domain", m.name(m.domain_name)},
              {"problem", m.name(m.problem.name)},
              {"seed", o.seed},
              {"types", types},
              {"objects", objects},
              {"regions", regions}};
}

}  // namespace

int run_record(const Context& ctx, const RecordOptions& o) {
  driver::Pipeline p(ctx.stdlib_dir);
  if (!p.load(o.domain, o.problem)) {
    std::cerr << p.errors();
    return kExitInputError;
  }
  std::ofstream file;
  if (!o.out.empty() && o.out != "-") {
    file.open(o.out);
    if (!file) {
      p.diags().report(frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(), {o.out, ""});
      std::cerr << p.errors();
      return kExitInputError;
    }
  }
  std::ostream& out = file.is_open() ? static_cast<std::ostream&>(file) : std::cout;
  planner::Task& t = p.task();
  out << header_json(p.module(), o).dump() << "\n";
  planner::RandomWalk walk(t, p.world(), o.seed);
  planner::WalkStep s;
  uint64_t done = 0;
  for (; done < o.steps && walk.step(o.refusals, &s); ++done) {
    json refused = json::array();
    for (const auto& r : s.refused) refused.push_back(json::array({r.prim, names_json(t, r.args)}));
    json line{{"step", done + 1},
              {"prim", s.prim},
              {"args", names_json(t, s.args)},
              {"before", literals_json(t, s.before)},
              {"after", literals_json(t, s.after)},
              {"refused", refused}};
    out << line.dump() << "\n";
  }
  out.flush();
  if (!out) {
    p.diags().report(frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(), {o.out, ""});
    std::cerr << p.errors();
    return kExitInputError;
  }
  if (done < o.steps)
    std::cerr << "hpn: the walk reached a state where no primitive applies after "
              << ir::count_of(done, "step") << "\n";
  if (file.is_open()) std::cerr << "recorded " << ir::count_of(done, "transition") << " to " << o.out << "\n";
  return kExitOk;
}

}  // namespace hpn::cli
