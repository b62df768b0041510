add_executable(sim_tests
  test_abp.cpp
  test_bad_input.cpp
  test_hard_cases.cpp
  test_kick_noise.cpp
  test_observables.cpp
  test_periodic.cpp
  test_run_and_tumble.cpp
  test_shuffling.cpp
  test_trap_order.cpp)
target_link_libraries(sim_tests PRIVATE abrods_core GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE ABRODS_BIN="$<TARGET_FILE:abrods>")
add_dependencies(sim_tests abrods)
gtest_discover_tests(sim_tests PROPERTIES LABELS sim DISCOVERY_TIMEOUT 30)
