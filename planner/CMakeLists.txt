# planner: states, goals, regression, conflicts, A* search, the HPN recursion
# and the symbolic world. Depends on ir only (worlds plug in through world.h).
add_library(hpn_planner values.cc state.cc task.cc eval.cc instantiate.cc conflicts.cc
  search.cc hpn.cc symbolic_world.cc)
target_link_libraries(hpn_planner PUBLIC hpn_ir)
