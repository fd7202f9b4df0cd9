# driver: the pipeline every command, test and benchmark runs (compile, task,
# world, run), with built-ins from outside hpn: external built-ins and their
# world (extensions.cc), the plugin loader (plugin.cc) and its C ABI
# (hpn_plugin.h). The top of the library graph: it joins the front end, the
# planner and the stdlib's world.
add_library(hpn_pipeline pipeline.cc extensions.cc plugin.cc)
target_link_libraries(hpn_pipeline PUBLIC hpn_frontend hpn_stdlib PRIVATE hpn_geometry ${CMAKE_DL_LIBS})
install(FILES hpn_plugin.h DESTINATION include/hpn RENAME plugin.h)
# Where plugins built with hpn (examples/plugin) find <hpn/plugin.h>.
configure_file(hpn_plugin.h ${PROJECT_BINARY_DIR}/include/hpn/plugin.h COPYONLY)

if(BUILD_TESTING)
  add_library(hpn_bad_abi_plugin MODULE bad_abi_plugin.cc)
  add_executable(driver_test extensions_test.cc)
  target_link_libraries(driver_test PRIVATE hpn_pipeline GTest::gtest_main)
  add_dependencies(driver_test hpn_bad_abi_plugin hpn_roads_plugin)
  target_compile_definitions(driver_test PRIVATE HPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HPN_BAD_ABI_PLUGIN="$<TARGET_FILE:hpn_bad_abi_plugin>" HPN_ROADS_PLUGIN="$<TARGET_FILE:hpn_roads_plugin>")
  gtest_discover_tests(driver_test DISCOVERY_TIMEOUT 60)
endif()
