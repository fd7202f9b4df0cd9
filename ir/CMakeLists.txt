# ir: the compiled module, its text dump and its verifier. Depends on nothing.
add_library(hpn_ir types.cc module.cc dump.cc verify.cc memory.cc)
target_include_directories(hpn_ir PUBLIC ${PROJECT_SOURCE_DIR})
# The stdlib's built-in signatures (builtins.def), read by the front end's
# type checker and the language server, implemented by stdlib/.
add_library(hpn_signatures stdlib_signatures.cc)
target_link_libraries(hpn_signatures PUBLIC hpn_ir)

if(BUILD_TESTING)
  # The verifier's tests build their modules with the front end.
  add_executable(ir_test verify_test.cc)
  target_link_libraries(ir_test PRIVATE hpn_ir hpn_frontend GTest::gtest_main)
  gtest_discover_tests(ir_test DISCOVERY_TIMEOUT 60)
endif()
