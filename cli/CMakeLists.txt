# cli: the `hpn` executable and its subcommands. Depends on everything.
# The viewer's page, style and script (viewer/) are embedded as strings.
set(HPN_VIEWER_ASSETS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.css
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/viewer -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc
    -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS ${HPN_VIEWER_ASSETS} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  COMMENT "Embedding the HTML viewer")
add_library(hpn_cli belief_json.cc cmd_lint.cc cmd_solve.cc cmd_test.cc cmd_render.cc cmd_validate.cc cmd_export.cc cmd_record.cc cmd_learn.cc cmd_train.cc output.cc
  solve_options.cc numeric_option.cc viewer_record.cc viewer_page.cc cmd_lsp.cc ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc)
target_link_libraries(hpn_cli PUBLIC hpn_frontend hpn_planner hpn_stdlib hpn_pipeline hpn_lsp hpn_learn hpn_ranker nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE hpn_geometry)
add_executable(hpn main.cc)
target_link_libraries(hpn PRIVATE hpn_cli CLI11::CLI11)
target_compile_definitions(hpn PRIVATE HPN_VERSION="${PROJECT_VERSION}")

if(BUILD_TESTING)
  add_executable(cli_test numeric_option_test.cc solve_options_test.cc)
  target_link_libraries(cli_test PRIVATE hpn_cli GTest::gtest_main)
  gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)
endif()
