# learn: operators learned from recorded transitions (docs/learning.md).
# Reads JSON, writes .hpn text; depends on no other hpn folder.
add_library(hpn_learn records.cc learner.cc invariants.cc write_domain.cc)
target_link_libraries(hpn_learn PUBLIC nlohmann_json::nlohmann_json)

if(BUILD_TESTING)
  add_executable(learn_test learn_test.cc)
  target_link_libraries(learn_test PRIVATE hpn_learn GTest::gtest_main)
  gtest_discover_tests(learn_test DISCOVERY_TIMEOUT 60)
endif()

# The candidate ranking model (ranker.cc) over Debian's libxgboost-dev.
find_path(XGBOOST_INCLUDE_DIR xgboost/c_api.h REQUIRED)
find_library(XGBOOST_LIBRARY xgboost REQUIRED)
add_library(hpn_ranker ranker.cc)
target_include_directories(hpn_ranker PRIVATE ${XGBOOST_INCLUDE_DIR})
target_link_libraries(hpn_ranker PRIVATE ${XGBOOST_LIBRARY})
if(BUILD_TESTING)
  add_executable(ranker_test ranker_test.cc)
  target_link_libraries(ranker_test PRIVATE hpn_ranker GTest::gtest_main)
  gtest_discover_tests(ranker_test DISCOVERY_TIMEOUT 60)
endif()
