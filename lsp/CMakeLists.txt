# lsp: the language server behind `hpn lsp` (docs/editors.md). Depends on the
# front end and the built-ins' signatures; no geometry.
add_library(hpn_lsp protocol.cc index.cc server.cc requests.cc)
target_link_libraries(hpn_lsp PUBLIC hpn_frontend hpn_signatures nlohmann_json::nlohmann_json)

if(BUILD_TESTING)
  add_executable(lsp_test lsp_test.cc)
  target_link_libraries(lsp_test PRIVATE hpn_lsp GTest::gtest_main)
  gtest_discover_tests(lsp_test DISCOVERY_TIMEOUT 60)
endif()
