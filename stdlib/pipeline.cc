// The pipeline: compile, task, world, run (pipeline.h).
#include "stdlib/pipeline.h"

#include "planner/symbolic_world.h"
#include "stdlib/geo_world.h"

namespace hpn::stdlib {

Pipeline::Pipeline(std::string stdlib_dir) : compilation_(std::move(stdlib_dir)) {}
Pipeline::~Pipeline() = default;

bool Pipeline::load(const std::string& domain_path, const std::string& problem_path, const WorldOptions& wo) {
  if (!compilation_.compile(domain_path, problem_path)) return false;
  return problem_path.empty() || build(wo);
}

bool Pipeline::load_text(const std::string& domain_text, const std::string& problem_text,
                         const WorldOptions& wo) {
  if (!compilation_.compile_text(domain_text, problem_text)) return false;
  return problem_text.empty() || build(wo);
}

bool Pipeline::build(const WorldOptions& wo) {
  const ir::Module& m = module();
  task_ = std::make_unique<planner::Task>(m);
  for (const auto& e : task_->init_errors) diags().report(frontend::DiagKind::Internal, e.loc, {e.message});
  if (!task_->init_errors.empty()) return false;
  if (!m.problem.world.present) {
    world_ = std::make_unique<planner::SymbolicWorld>(*task_);
    return true;
  }
  std::vector<WorldIssue> issues;
  std::unique_ptr<GeometricWorld> g = GeometricWorld::create(m, *task_, wo, &issues);
  if (!g) {
    for (const auto& i : issues) diags().report(frontend::DiagKind::BadGeometry, i.loc, {i.message});
    return false;
  }
  geometric_ = g.get();
  world_ = std::move(g);
  return true;
}

planner::RunResult Pipeline::run(const planner::HpnOptions& options) {
  return planner::run_hpn(*task_, *world_, options);
}

std::string Pipeline::errors() {
  diags().sort();
  return diags().render_text(compilation_.sources());
}

}  // namespace hpn::stdlib
