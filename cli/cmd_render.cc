// `hpn render`: draw a problem's world (and with --plan, a solved run) as SVG.
#include <iostream>

#include "cli/commands.h"
#include "cli/solve_options.h"
#include "stdlib/pipeline.h"

namespace hpn::cli {

int run_render(const Context& ctx, const RenderOptions& o) {
  stdlib::Pipeline p(ctx.stdlib_dir);
  stdlib::WorldOptions wo;
  wo.seed = o.seed;
  bool loaded = p.load(o.domain, o.problem, wo);
  if (loaded && !p.has_world_block()) {
    p.diags().report(frontend::DiagKind::NoWorldToDraw, p.module().problem.loc);
    loaded = false;
  }
  if (!loaded) {
    std::cerr << p.errors();
    return kExitInputError;
  }
  planner::RunResult run;
  if (o.plan) {
    SolveOptions so;  // solve's defaults, so the drawing shows the run `hpn solve` makes
    so.seed = o.seed;
    so.quiet = true;
    run = p.run(hpn_options(so, p.module()));
  }
  if (stdlib::draw_svg(p.module(), p.task(), p.world(), o.plan ? &run : nullptr, o.out) !=
      stdlib::DrawResult::kOk) {
    p.diags().report(frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(), {o.out, ""});
    std::cerr << p.errors();
    return kExitInputError;
  }
  return kExitOk;
}

}  // namespace hpn::cli
