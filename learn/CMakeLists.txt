# learn: operators learned from recorded transitions (docs/learning.md).
# Reads JSON, writes .hpn text; depends on no other hpn folder.
add_library(hpn_learn records.cc learner.cc invariants.cc write_domain.cc)
target_link_libraries(hpn_learn PUBLIC nlohmann_json::nlohmann_json)

if(BUILD_TESTING)
  add_executable(learn_test learn_test.cc)
  target_link_libraries(learn_test PRIVATE hpn_learn GTest::gtest_main)
  gtest_discover_tests(learn_test DISCOVERY_TIMEOUT 60)
endif()
