# Benchmarks (see docs/performance.md; bench/run runs them and writes it).
find_package(benchmark REQUIRED)

add_executable(bench-step step_timer.cpp)
target_link_libraries(bench-step PRIVATE abrods_core)

add_executable(bench-free-rod free_rod.cpp)
target_link_libraries(bench-free-rod PRIVATE abrods_core)

add_executable(bench-kernels kernels.cpp)
target_link_libraries(bench-kernels PRIVATE abrods_core benchmark::benchmark)
target_compile_definitions(bench-kernels
                           PRIVATE ABRODS_BULK_INI="${CMAKE_CURRENT_SOURCE_DIR}/scenes/bulk.ini")

# bench/run --quick runs every benchmark at a tiny size (< 1 min), so none can rot.
if(ABRODS_BUILD_TESTS)
  enable_testing()  # the top level enables it only after this directory
  add_test(NAME bench.run_quick
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run --quick --build ${PROJECT_BINARY_DIR})
  set_tests_properties(bench.run_quick PROPERTIES LABELS bench TIMEOUT 240)
endif()
