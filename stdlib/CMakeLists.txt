# stdlib: the geometric world that implements the built-ins over geometry/
# (their signatures are ir/stdlib_signatures.cc, below the front end), and
# the .hpn preludes in prelude/.
add_library(hpn_stdlib
  draw.cc draw_labels.cc geo_world.cc geo_scene.cc geo_kept.cc geo_routes.cc geo_grip.cc geo_blockers.cc geo_suggest.cc geo_place.cc
  geo_paths.cc geo_order.cc geo_carry.cc geo_looks.cc geo_belief_state.cc geo_belief.cc geo_exec.cc geo_features.cc)
target_link_libraries(hpn_stdlib PUBLIC hpn_planner hpn_signatures PRIVATE hpn_geometry)

if(BUILD_TESTING)
  add_executable(stdlib_test belief_test.cc draw_test.cc geo_world_test.cc placement_test.cc grip_test.cc order_test.cc)
  target_link_libraries(stdlib_test PRIVATE hpn_pipeline hpn_geometry GTest::gtest_main)
  target_compile_definitions(stdlib_test PRIVATE HPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(stdlib_test DISCOVERY_TIMEOUT 60)
endif()
