// Temporary: the geometric world is not built yet (TODO(#4)).
#include "stdlib/world_factory.h"

namespace hpn::stdlib {

std::unique_ptr<planner::World> make_geometric_world(const ir::Module&, planner::Task&,
                                                     const WorldOptions&, std::string* error) {
  *error = "problems with a world are not supported yet";
  return nullptr;
}

bool draw_svg(const ir::Module&, planner::Task&, planner::World&, const planner::RunResult*,
              const std::string&, std::string* error) {
  *error = "SVG drawing is not supported yet";
  return false;
}

}  // namespace hpn::stdlib
