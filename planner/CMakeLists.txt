# planner: states, goals, regression, conflicts, heuristics, best-first search, the HPN recursion
# and the symbolic world. Depends on ir only (worlds plug in through world.h).
add_library(hpn_planner values.cc state.cc task.cc eval.cc instantiate.cc conflicts.cc
  instance_cache.cc goal_count_heuristic.cc relaxed_heuristic.cc heuristics.cc grounding.cc mutex.cc
  forward_relaxed.cc forward_search.cc landmarks.cc
  action_elimination.cc
  serialize.cc
  search.cc eager_search.cc hpn.cc hpn_plan.cc hpn_postprocess.cc hpn_execute.cc run_text.cc
  symbolic_world.cc replay.cc random_walk.cc axioms.cc)
target_link_libraries(hpn_planner PUBLIC hpn_ir)

if(BUILD_TESTING)
  add_executable(planner_test planner_test.cc search_test.cc forward_search_test.cc replay_test.cc
                 serialize_test.cc no_plan_test.cc eval_test.cc conflicts_test.cc grounding_test.cc
                 instance_cache_test.cc derived_test.cc relevance_test.cc landmarks_test.cc
                 wide_test.cc random_walk_test.cc)
  target_link_libraries(planner_test PRIVATE hpn_planner hpn_pipeline GTest::gtest_main)
  target_compile_definitions(planner_test PRIVATE HPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(planner_test DISCOVERY_TIMEOUT 60)
endif()
