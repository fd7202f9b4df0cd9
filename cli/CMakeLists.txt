# cli: the `hpn` executable and its subcommands. Depends on everything.
add_library(hpn_cli cmd_lint.cc cmd_solve.cc cmd_test.cc cmd_render.cc cmd_validate.cc cmd_export.cc output.cc
  solve_options.cc)
target_link_libraries(hpn_cli PUBLIC hpn_frontend hpn_planner hpn_stdlib hpn_pipeline nlohmann_json::nlohmann_json CLI11::CLI11)
add_executable(hpn main.cc)
target_link_libraries(hpn PRIVATE hpn_cli CLI11::CLI11)
target_compile_definitions(hpn PRIVATE HPN_VERSION="${PROJECT_VERSION}")
