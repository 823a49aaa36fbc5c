# libFuzzer targets (clang only; the `sanitize` preset builds them with ASan + UBSan). Each is also
# a ctest test that fuzzes for SMOOTHBENCH_FUZZ_SECONDS from its seeds and fails on any crash,
# leak, hang (an input running over 10 s), sanitizer report or broken invariant (the targets abort
# on a "fuzz finding"). New inputs go to build/<preset>/fuzz/corpus/<target>/, crashing ones to
# build/<preset>/fuzz/artifacts/. A fixed seed (1): a clean clone fuzzes the same inputs first
# every time, so CI does not fail at random on a finding another run would not make. Longer runs:
# tests/README.md, "Sanitizers and fuzzing".
set(SMOOTHBENCH_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs as a ctest test")

set(fuzz_seed_scenario ${PROJECT_SOURCE_DIR}/data/scenarios)
set(fuzz_seed_table ${PROJECT_SOURCE_DIR}/data/tables)
set(fuzz_seed_results_json ${CMAKE_CURRENT_SOURCE_DIR}/seeds/results_json)
set(fuzz_seed_results_csv ${CMAKE_CURRENT_SOURCE_DIR}/seeds/results_csv)
set(fuzz_seed_path_json ${CMAKE_CURRENT_SOURCE_DIR}/seeds/path_json)
set(fuzz_seed_composite_solver "")
set(fuzz_seed_dubins_solver "")

foreach(target scenario_loader table_definition results_json results_csv path_json
               composite_solver dubins_solver)
  set(fuzzer ${target}_fuzz)
  add_executable(${fuzzer} ${target}_fuzz.cpp)
  target_include_directories(${fuzzer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(${fuzzer} PRIVATE smoothbench_run smoothbench_scenario
                        smoothbench_baselines smoothbench_warnings)
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)

  set(corpus ${CMAKE_BINARY_DIR}/fuzz/corpus/${target})
  set(artifacts ${CMAKE_BINARY_DIR}/fuzz/artifacts/${target}/)
  file(MAKE_DIRECTORY ${corpus} ${artifacts})
  add_test(NAME Fuzz.${target}
           COMMAND ${fuzzer} -seed=1 -max_total_time=${SMOOTHBENCH_FUZZ_SECONDS} -timeout=10
                   -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1
                   -artifact_prefix=${artifacts} ${corpus} ${fuzz_seed_${target}})
  set_tests_properties(Fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
