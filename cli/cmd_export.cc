// `hpn export-pddl DOMAIN PROBLEM [-o DIR]`: the symbolic part of an .hpn
// domain and problem as PDDL a classical planner accepts
// (frontend/pddl_write.cc), written to DIR/domain.pddl and DIR/PROBLEM.pddl.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.h"
#include "driver/pipeline.h"
#include "frontend/pddl.h"

namespace hpn::cli {

int run_export(const Context& ctx, const ExportOptions& o) {
  driver::Pipeline p(ctx.stdlib_dir);
  if (!p.load(o.domain, o.problem)) {
    std::cerr << p.errors();
    return kExitInputError;
  }
  const ir::Module& m = p.module();
  if (p.has_world_block()) {
    p.diags().report(frontend::DiagKind::HasWorld, m.problem.loc);
    std::cerr << p.errors();
    return kExitInputError;
  }
  frontend::pddl::Export ex = frontend::pddl::write_pddl(m);
  if (!ex.error.empty()) {
    p.diags().report(frontend::DiagKind::NotExportable, ex.loc, {ex.error});
    std::cerr << p.errors();
    return kExitInputError;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.dir, ec);
  auto dir = std::filesystem::path(o.dir);
  std::string domain_file = (dir / "domain.pddl").string();
  std::string problem_file = (dir / (frontend::pddl::pddl_name(m.name(m.problem.name)) + ".pddl")).string();
  for (const auto& [path, text] : {std::pair{domain_file, ex.domain}, std::pair{problem_file, ex.problem}}) {
    std::ofstream out(path);
    out << text;
    if (!out) p.diags().report(frontend::DiagKind::CannotWrite, ir::SourceLoc::nowhere(), {path, ""});
  }
  if (p.diags().has_errors()) {
    std::cerr << p.errors();
    return kExitInputError;
  }
  std::cout << "wrote " << domain_file << " and " << problem_file << "\n";
  return kExitOk;
}

}  // namespace hpn::cli
