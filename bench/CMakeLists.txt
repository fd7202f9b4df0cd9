# bench: Google Benchmark binaries; bench/bench.py drives them and the CLI and
# writes docs/results.md.
find_package(benchmark REQUIRED)
add_executable(builtins_bench builtins_bench.cc)
target_link_libraries(builtins_bench PRIVATE hpn_pipeline hpn_geometry benchmark::benchmark)
target_compile_definitions(builtins_bench PRIVATE HPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(BUILD_TESTING)
  # The benchmark script in quick mode, so that it cannot rot.
  add_test(NAME bench_quick COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench.py ${PROJECT_BINARY_DIR} --quick)
  set_tests_properties(bench_quick PROPERTIES TIMEOUT 900)
  add_test(NAME ipc_search_quick COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/ipc_search.py ${PROJECT_BINARY_DIR} --quick)
  set_tests_properties(ipc_search_quick PROPERTIES TIMEOUT 300)
  # Debian's interpreter where there is one: its python3-shapely is what lower_bound.py needs.
  set(_bench_python python3)
  if(EXISTS /usr/bin/python3)
    set(_bench_python /usr/bin/python3)
  endif()
  add_test(NAME lower_bound_test COMMAND ${_bench_python} ${CMAKE_CURRENT_SOURCE_DIR}/lower_bound_test.py)
  add_test(NAME redundancy_quick COMMAND ${_bench_python} ${CMAKE_CURRENT_SOURCE_DIR}/redundancy.py ${PROJECT_BINARY_DIR} --quick)
  set_tests_properties(redundancy_quick PROPERTIES TIMEOUT 300)
  add_test(NAME paper_table_quick COMMAND ${_bench_python} ${CMAKE_CURRENT_SOURCE_DIR}/paper_table ${PROJECT_BINARY_DIR} --quick)
  set_tests_properties(paper_table_quick PROPERTIES TIMEOUT 900)
endif()
