// `hpn render`: draw a problem's world (and with --plan, a solved run) as SVG.
#include <iostream>

#include "cli/commands.h"
#include "frontend/compile.h"
#include "planner/hpn.h"
#include "planner/task.h"
#include "stdlib/world_factory.h"

namespace hpn::cli {

int run_render(const Context& ctx, const RenderOptions& o) {
  frontend::Compilation c(ctx.stdlib_dir);
  if (!c.compile(o.domain, o.problem)) {
    c.diags().sort();
    std::cerr << c.diags().render_text(c.sources());
    return kExitInputError;
  }
  const ir::Module& m = c.module();
  if (!m.problem.world.present) {
    std::cerr << o.problem << ": error: the problem has no world to draw\n";
    return kExitInputError;
  }
  planner::Task task(m);
  std::string error;
  stdlib::WorldOptions wo;
  wo.seed = o.seed;
  std::vector<stdlib::WorldIssue> issues;
  auto world = stdlib::make_geometric_world(m, task, wo, &issues);
  if (!world) {
    for (const auto& i : issues) c.diags().report(frontend::DiagKind::BadGeometry, i.loc, {i.message});
    c.diags().sort();
    std::cerr << c.diags().render_text(c.sources());
    return kExitInputError;
  }
  planner::RunResult run;
  if (o.plan) {
    planner::HpnOptions ho;
    ho.seed = o.seed;
    run = planner::run_hpn(task, *world, ho);
  }
  if (!stdlib::draw_svg(m, task, *world, o.plan ? &run : nullptr, o.out, &error)) {
    std::cerr << "error: " << error << "\n";
    return kExitInputError;
  }
  return kExitOk;
}

}  // namespace hpn::cli
