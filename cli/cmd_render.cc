// `hpn render`: draw a problem's world (and with --plan, a solved run) as
// SVG, or as the viewer's HTML page.
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/solve_options.h"
#include "cli/viewer_page.h"
#include "cli/viewer_record.h"
#include "driver/pipeline.h"
#include "stdlib/draw.h"

namespace hpn::cli {

int run_render(const Context& ctx, const RenderOptions& o) {
  driver::Pipeline p(ctx.stdlib_dir);
  if (o.out.empty() && o.html.empty()) {
    p.diags().report(frontend::DiagKind::Usage, ir::SourceLoc::nowhere(),
                     {"render needs -o FILE.svg, --html FILE.html or both"});
    std::cerr << p.errors() << "run 'hpn help' for usage\n";
    return kExitUsage;
  }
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
  RunRecorder recorder(p.task(), p.geometric());
  if (o.plan) {
    SolveOptions so;  // solve's defaults, so the drawing shows the run `hpn solve` makes
    so.seed = o.seed;
    so.quiet = true;
    planner::HpnOptions ho = hpn_options(so, p.module());
    ho.on_step = [&recorder](const planner::ExecutedStep& s) { recorder.on_step(s); };
    run = p.run(ho);
  }
  if (!o.out.empty() && stdlib::draw_svg(p.module(), p.geometric(), o.plan ? &run : nullptr, o.out) !=
                            stdlib::DrawResult::kOk) {
    p.diags().report(frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(), {o.out, ""});
  }
  if (!o.html.empty()) {
    std::ofstream out(o.html, std::ios::binary | std::ios::trunc);
    out << viewer_page(viewer_document(o.plan ? &run : nullptr, p.task(), recorder));
    if (!out) p.diags().report(frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(), {o.html, ""});
  }
  if (p.diags().has_errors()) {
    std::cerr << p.errors();
    return kExitInputError;
  }
  return kExitOk;
}

}  // namespace hpn::cli
