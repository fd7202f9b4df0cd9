# tests: property tests, golden tests of the front end, the examples' golden
# plans (through `hpn test`), end-to-end checks of exit codes and output.
add_executable(property_test property_test.cc)
target_link_libraries(property_test PRIVATE hpn_pipeline GTest::gtest_main)
target_compile_definitions(property_test PRIVATE HPN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(property_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_test(NAME golden_frontend
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/check.sh $<TARGET_FILE:hpn>)
add_test(NAME golden_examples
         COMMAND $<TARGET_FILE:hpn> test ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/run.sh $<TARGET_FILE:hpn> ${PROJECT_SOURCE_DIR})
# Skipped (exit 77) without the IPC instances of ../shared/pddl, after the
# checks that need none of them.
add_test(NAME pddl_end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pddl/run.sh $<TARGET_FILE:hpn> ${PROJECT_SOURCE_DIR})
set_tests_properties(pddl_end_to_end PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
# ... and that skip is real: without them the suite exits 77 naming what it did not run.
add_test(NAME pddl_without_ipc
         COMMAND bash -c "out=$(HPN_PDDL_DIR=/nonexistent bash \"$0\" \"$1\" \"$2\"); code=$?; echo \"$out\"
                          [ $code -eq 77 ] && echo \"$out\" | grep -qx 'SKIP blocks/probBLOCKS-4-0: no /nonexistent' &&
                          echo \"$out\" | grep -qE '^[0-9]+ passed, 0 failed, 14 skipped$'"
                 ${CMAKE_CURRENT_SOURCE_DIR}/pddl/run.sh $<TARGET_FILE:hpn> ${PROJECT_SOURCE_DIR})
set_tests_properties(pddl_without_ipc PROPERTIES TIMEOUT 300)
# .ci/run prints each stage it skips and why, and a skipped stage fails the
# run unless HPN_CI_ALLOW_SKIP=1 (no stage runs here: none is selected in time).
add_test(NAME ci_stages
         COMMAND bash -c "run() { env -u HPN_CI_ALLOW_SKIP HPN_CI_STAGES='sanitizers fuzz' HPN_CI_SANITIZERS_BY=-1 HPN_CI_FUZZ_BY=-1 \"$@\" bash \"$0\"; }
                          out=$(run) && { echo \"$out\"; echo 'FAIL: skipped stages passed'; exit 1; }
                          echo \"$out\"
                          echo \"$out\" | grep -qx '==> release: SKIPPED: not in HPN_CI_STAGES' &&
                          echo \"$out\" | grep -qE '^==> sanitizers: SKIPPED: 0m0[0-9]s have passed, more than' &&
                          echo \"$out\" | grep -qx 'CI: FAILED: 4 stage(s) skipped (HPN_CI_ALLOW_SKIP=1 lets a run pass without them)' &&
                          run HPN_CI_ALLOW_SKIP=1 | grep -qx 'CI: 4 stage(s) skipped, allowed by HPN_CI_ALLOW_SKIP=1'"
                 ${PROJECT_SOURCE_DIR}/.ci/run)
set_tests_properties(ci_stages PROPERTIES TIMEOUT 60)
# The HTML viewer in headless Chromium; skipped (exit 77) without Chromium,
# Node.js 20 or playwright-core.
add_test(NAME viewer_browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run.sh $<TARGET_FILE:hpn>)
set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The language server through the protocol, as an editor drives it.
add_test(NAME lsp_protocol
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/lsp/protocol_test.py $<TARGET_FILE:hpn> ${PROJECT_SOURCE_DIR})
set_tests_properties(lsp_protocol PROPERTIES TIMEOUT 300)
# A real client: headless Neovim's built-in LSP client; skipped (77) without nvim.
add_test(NAME lsp_neovim COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lsp/neovim_test.sh $<TARGET_FILE:hpn>)
set_tests_properties(lsp_neovim PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# The VS Code extension's TextMate grammar through vscode-textmate; skipped without Node.js.
add_test(NAME editor_grammar COMMAND bash ${PROJECT_SOURCE_DIR}/editors/vscode/test/run.sh)
set_tests_properties(editor_grammar PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# The Python module (python/, docs/extending.md): hpn.solve against the
# command line on every example, Python built-ins and worlds, the examples in
# examples/python with their golden outputs (regenerate: add --update).
if(HPN_HAVE_PYTHON)
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_hpn.py $<TARGET_FILE:hpn> ${PROJECT_SOURCE_DIR})
  if(HPN_PYTHON_PRELOAD)
    # Instrumented module, uninstrumented interpreter: the runtimes first;
    # the interpreter's own allocations are not leak-checked.
    set_tests_properties(python_module PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LD_PRELOAD=${HPN_PYTHON_PRELOAD};ASAN_OPTIONS=detect_leaks=0" TIMEOUT 1200)
  else()
    set_tests_properties(python_module PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python" TIMEOUT 600)
  endif()
endif()

# The differential harness (tests/differential/, docs/testing.md): random
# .hpn and PDDL tasks under every configuration that must agree on
# solvability, judged by an oracle that shares no code with hpn. In-process
# through the Python module where it is built (3,000 cases in about a
# minute and a half); 80 as subprocesses of the instrumented hpn under the
# sanitizers.
if(HPN_HAVE_PYTHON AND NOT HPN_SANITIZE)
  add_test(NAME differential
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/differential/run.py --cases 1500 --seed 1)
  set_tests_properties(differential PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
                       SKIP_RETURN_CODE 77 TIMEOUT 900)
else()
  add_test(NAME differential
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/differential/run.py --cases 40 --seed 1
                   --hpn $<TARGET_FILE:hpn>)
  set_tests_properties(differential PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# The independent geometric plan checker (tests/geo_check/, docs/testing.md):
# every example with a world (its hpn-test cases too) and fault runs of the
# doorway and wash, replayed with geometry of its own (Debian's
# python3-shapely, so /usr/bin/python3 where it exists); and hand-corrupted
# runs it must reject. Skipped (77) without shapely.
find_program(HPN_GEO_CHECK_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HPN_GEO_CHECK_PYTHON)
  set(HPN_GEO_CHECK_PYTHON python3)
endif()
add_test(NAME geo_check
         COMMAND ${HPN_GEO_CHECK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/geo_check/run_examples.py
                 $<TARGET_FILE:hpn> ${PROJECT_SOURCE_DIR})
set_tests_properties(geo_check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
add_test(NAME geo_check_corrupt
         COMMAND ${HPN_GEO_CHECK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/geo_check/test_corrupt.py
                 $<TARGET_FILE:hpn> ${PROJECT_SOURCE_DIR})
set_tests_properties(geo_check_corrupt PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# Operators learned from random walks, end to end (docs/learning.md).
add_test(NAME learn_end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/learn/run.sh $<TARGET_FILE:hpn> ${PROJECT_SOURCE_DIR})
set_tests_properties(learn_end_to_end PROPERTIES TIMEOUT 600)
