add_executable(sim_tests
  test_abp.cpp
  test_periodic.cpp)
target_link_libraries(sim_tests PRIVATE abrods_core GTest::gtest_main)
gtest_discover_tests(sim_tests PROPERTIES LABELS sim DISCOVERY_TIMEOUT 30)
