// `hpn solve`: compile, build the world, run HPN, print the result.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/output.h"
#include "cli/solve_options.h"
#include "cli/solve_run.h"
#include "frontend/compile.h"
#include "planner/hpn.h"
#include "planner/symbolic_world.h"
#include "planner/task.h"
#include "stdlib/world_factory.h"

namespace hpn::cli {

SolveOutput solve_to_strings(const Context& ctx, const SolveOptions& o) {
  SolveOutput r;
  frontend::Compilation c(ctx.stdlib_dir);
  if (!c.compile(o.domain, o.problem)) {
    c.diags().sort();
    r.err = c.diags().render_text(c.sources());
    r.code = kExitInputError;
    return r;
  }
  const ir::Module& m = c.module();
  planner::Task task(m);
  if (!task.init_errors.empty()) {
    r.err = o.problem + ": error: " + task.init_errors.front() + "\n";
    r.code = kExitInputError;
    return r;
  }
  std::unique_ptr<planner::World> world;
  if (m.problem.world.present) {
    stdlib::WorldOptions wo;
    wo.seed = o.seed;
    wo.slip = o.slip;
    std::vector<stdlib::WorldIssue> issues;
    world = stdlib::make_geometric_world(m, task, wo, &issues);
    if (!world) {
      for (const auto& i : issues) c.diags().report(frontend::DiagKind::BadGeometry, i.loc, {i.message});
      c.diags().sort();
      r.err = c.diags().render_text(c.sources());
      r.code = kExitInputError;
      return r;
    }
  } else {
    world = std::make_unique<planner::SymbolicWorld>();
  }
  planner::HpnOptions ho =
      hpn_options(o, m.effects_mirrored && !m.problem.world.present, m.problem.world.present);
  // Progress for long searches, on stderr only when it is a terminal (CLI.md),
  // at most five times a second, erased when the run ends.
  bool shown = false;
  if (!o.quiet && isatty(STDERR_FILENO)) {
    auto began = planner::Clock::now();
    auto last = began;
    ho.progress = [&shown, began, last](uint64_t expansions) mutable {
      auto now = planner::Clock::now();
      if (now - last < std::chrono::milliseconds(200)) return;
      last = now;
      std::fprintf(stderr, "\rhpn: planning, %llu expansions in this search, %.1f s\033[K",
                   static_cast<unsigned long long>(expansions),
                   std::chrono::duration<double>(now - began).count());
      std::fflush(stderr);
      shown = true;
    };
  }
  planner::RunResult run = planner::run_hpn(task, *world, ho);
  if (shown) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  if (!o.peak_memory) run.stats.peak_memory_mb = -1;  // it varies from run to run: only when asked

  if (o.json) {
    r.out = json_output(run, m.name(m.domain_name), m.name(m.problem.name), o.tree).dump(2) + "\n";
  } else {
    r.out = text_output(run, o.tree);
    if (run.status != planner::Outcome::kSolved) r.err = run.explanation + "\n";
  }
  if (!o.tree_dot.empty()) {
    std::ofstream(o.tree_dot) << tree_dot(run.tree);
  }
  if (!o.plan_out.empty()) {
    std::ofstream(o.plan_out) << ipc_plan(run);
  }
  if (!o.svg.empty()) {
    std::string svg_error;
    if (!stdlib::draw_svg(m, task, *world, &run, o.svg, &svg_error)) {
      r.err += "error: " + svg_error + "\n";
    }
  }
  switch (run.status) {
    case planner::Outcome::kSolved: r.code = kExitOk; break;
    case planner::Outcome::kNoPlan: r.code = kExitNoPlan; break;
    case planner::Outcome::kFailed: r.code = kExitFailed; break;
    case planner::Outcome::kLimit: r.code = kExitLimit; break;
  }
  return r;
}

int run_solve(const Context& ctx, const SolveOptions& o) {
  SolveOutput r = solve_to_strings(ctx, o);
  std::cout << r.out;
  std::cerr << r.err;
  return r.code;
}

}  // namespace hpn::cli
