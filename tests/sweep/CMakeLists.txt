# The sweep tools are Python (Debian's /usr/bin/python3, standard library only).
add_test(NAME sweep_tools COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py -v)
set_tests_properties(sweep_tools PROPERTIES LABELS sim
                     ENVIRONMENT "ABRODS_BIN=$<TARGET_FILE:abrods>")
# The readings of the sweeps' time series that docs/experiments.md quotes.
add_test(NAME experiment_readings COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_experiments.py -v)
set_tests_properties(experiment_readings PROPERTIES LABELS sim)
# Bad input to abrods-sweep, refused before any run starts.
add_test(NAME sweep_refusals COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_refusals.py -v)
set_tests_properties(sweep_refusals PROPERTIES LABELS sim
                     ENVIRONMENT "ABRODS_BIN=$<TARGET_FILE:abrods>")
