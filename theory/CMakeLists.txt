find_package(GSL REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)

# The theory library: GSL only, so it builds and tests without Box2D.
add_library(abrods_theory STATIC
  closed_form.cpp
  steppers.cpp
  area_integrator.cpp
  aggregate_ode.cpp
  finite_trap.cpp
  wedge_energy.cpp
  threshold_fit.cpp
  csv_cells.cpp
)
target_include_directories(abrods_theory PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(abrods_theory PUBLIC GSL::gsl GSL::gslcblas)

# The command line, as a library so the tests can call the subcommands directly.
add_library(abrods_theory_cli STATIC
  cli.cpp
  report.cpp
  commands.cpp
  command_params.cpp
  cmd_predict.cpp
  cmd_ode.cpp
  cmd_trap.cpp
  cmd_energy.cpp
  cmd_fit.cpp
)
target_link_libraries(abrods_theory_cli PUBLIC abrods_theory Boost::program_options)

add_executable(thetac-predict thetac_predict.cpp)
target_link_libraries(thetac-predict PRIVATE abrods_theory_cli)
install(TARGETS thetac-predict RUNTIME DESTINATION bin COMPONENT tools)

# The work-precision benchmark (bench/theory); built here so it builds without the simulator.
add_executable(ode-work-precision ${PROJECT_SOURCE_DIR}/bench/theory/ode_work_precision.cpp)
target_link_libraries(ode-work-precision PRIVATE abrods_theory)
