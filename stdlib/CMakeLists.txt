# stdlib: the built-in signatures (read by the type checker) and, later, their
# implementations over geometry. The .hpn preludes live in prelude/.
add_library(hpn_signatures signatures.cc)
target_link_libraries(hpn_signatures PUBLIC hpn_ir)

add_library(hpn_stdlib world_factory.cc geo_world.cc geo_suggest.cc geo_place.cc geo_kept.cc geo_exec.cc geo_grip.cc geo_look.cc geo_belief.cc)
target_link_libraries(hpn_stdlib PUBLIC hpn_planner hpn_signatures PRIVATE hpn_geometry)
# The pipeline every command, test and benchmark runs: compile, task, world.
add_library(hpn_pipeline pipeline.cc extensions.cc plugin.cc)
target_link_libraries(hpn_pipeline PUBLIC hpn_frontend hpn_stdlib PRIVATE hpn_geometry ${CMAKE_DL_LIBS})
install(FILES hpn_plugin.h DESTINATION include/hpn RENAME plugin.h)
# Where plugins built with hpn (examples/plugin) find <hpn/plugin.h>.
configure_file(hpn_plugin.h ${PROJECT_BINARY_DIR}/include/hpn/plugin.h COPYONLY)

if(BUILD_TESTING)
  add_library(hpn_bad_abi_plugin MODULE bad_abi_plugin.cc)
  add_executable(stdlib_test belief_test.cc geo_world_test.cc placement_test.cc grip_test.cc extensions_test.cc)
  target_link_libraries(stdlib_test PRIVATE hpn_pipeline hpn_geometry GTest::gtest_main)
  add_dependencies(stdlib_test hpn_bad_abi_plugin hpn_roads_plugin)
  target_compile_definitions(stdlib_test PRIVATE HPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HPN_BAD_ABI_PLUGIN="$<TARGET_FILE:hpn_bad_abi_plugin>" HPN_ROADS_PLUGIN="$<TARGET_FILE:hpn_roads_plugin>")
  gtest_discover_tests(stdlib_test DISCOVERY_TIMEOUT 60)
endif()
