add_executable(theory_tests
  test_closed_form.cpp
  test_aggregate_ode.cpp
  test_cli.cpp
  test_wedge_energy.cpp
  test_finite_trap.cpp
  test_threshold_fit.cpp
)
target_link_libraries(theory_tests PRIVATE abrods_theory_cli GTest::gtest_main)
gtest_discover_tests(theory_tests TEST_PREFIX "theory." PROPERTIES LABELS theory)

# The installed binary itself: default output and the exit status of bad input.
add_test(NAME theory.cli.paper_estimate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper_estimate.sh $<TARGET_FILE:thetac-predict>)
add_test(NAME theory.cli.bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:thetac-predict>)
set_tests_properties(theory.cli.paper_estimate theory.cli.bad_input PROPERTIES LABELS theory)

# Keeps the work-precision benchmark (bench/theory) from rotting.
add_test(NAME theory.bench.work_precision_quick
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_quick.sh $<TARGET_FILE:ode-work-precision>
                 ${PROJECT_SOURCE_DIR}/bench/theory/plot_work_precision.py)
set_tests_properties(theory.bench.work_precision_quick PROPERTIES LABELS theory)
