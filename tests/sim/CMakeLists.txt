add_executable(sim_tests
  test_abp.cpp
  test_bad_input.cpp
  test_checkpoint.cpp
  test_hard_cases.cpp
  test_kick_noise.cpp
  test_observables.cpp
  test_periodic.cpp
  test_run_and_tumble.cpp
  test_shuffling.cpp
  test_styles.cpp
  test_trap_order.cpp
  test_trapping.cpp
  # Styles added in one file each (test_styles.cpp).
  example_counter.cpp
  example_drift.cpp)
target_link_libraries(sim_tests PRIVATE abrods_core GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE ABRODS_BIN="$<TARGET_FILE:abrods>")
add_dependencies(sim_tests abrods)
gtest_discover_tests(sim_tests PROPERTIES LABELS sim DISCOVERY_TIMEOUT 30)

# Every shipped scene runs (briefly) as `abrods --config models/X.ini`.
file(GLOB ABRODS_SCENES ${PROJECT_SOURCE_DIR}/models/*.ini)
foreach(scene ${ABRODS_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME scene_${name} COMMAND abrods --config ${scene} --duration 3 --quiet)
  set_tests_properties(scene_${name} PROPERTIES LABELS sim PASS_REGULAR_EXPRESSION "eta = ")
endforeach()
