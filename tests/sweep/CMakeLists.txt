# The sweep tools are Python (Debian's /usr/bin/python3, standard library only).
add_test(NAME sweep_tools COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py -v)
set_tests_properties(sweep_tools PROPERTIES LABELS sim
                     ENVIRONMENT "ABRODS_BIN=$<TARGET_FILE:abrods>")
# The readings of the sweeps' time series that docs/experiments/ quotes.
add_test(NAME experiment_readings COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_experiments.py -v)
set_tests_properties(experiment_readings PROPERTIES LABELS sim)
# fill_tables.py: blocks found in any page under docs/, and docs/results.md's cells.
add_test(NAME fill_tables COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_fill_tables.py -v)
set_tests_properties(fill_tables PROPERTIES LABELS sim)
