# frontend: lexer, parser, AST, lowering to IR, diagnostics, lint, fmt.
# Depends on ir and the stdlib signatures only (never on geometry).
add_library(hpn_frontend
  source.cc diagnostics.cc lexer.cc parser.cc
  lower.cc lower_builtins.cc lower_expr.cc lower_problem.cc conflict_match.cc
  compile.cc lint.cc format.cc pddl_parse.cc pddl_translate.cc pddl_types.cc pddl_formula.cc pddl_invariants.cc pddl_plan.cc pddl_write.cc)
target_link_libraries(hpn_frontend PUBLIC hpn_ir hpn_signatures PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(hpn_frontend PRIVATE HPN_SOURCE_STDLIB="${HPN_SOURCE_STDLIB}")

if(BUILD_TESTING)
  add_executable(frontend_test lexer_test.cc parser_test.cc lower_test.cc format_test.cc pddl_test.cc pddl_types_test.cc
    pddl_when_test.cc pddl_derived_test.cc deadline_test.cc)
  target_link_libraries(frontend_test PRIVATE hpn_frontend GTest::gtest_main)
  gtest_discover_tests(frontend_test DISCOVERY_TIMEOUT 60)
endif()
