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
# Bad input to abrods-sweep, refused before any run starts.
add_test(NAME sweep_refusals COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_refusals.py -v)
set_tests_properties(sweep_refusals PROPERTIES LABELS sim
                     ENVIRONMENT "ABRODS_BIN=$<TARGET_FILE:abrods>")
# Every experiment's tables against the committed docs (abrods-report --check over
# experiments/*.toml): minutes, as it rereads the committed sweeps.
file(GLOB ABRODS_MANIFESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/experiments/*.toml)
add_test(NAME experiments_report
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/abrods-report --check ${ABRODS_MANIFESTS}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(experiments_report PROPERTIES LABELS long)
# The manifests and the report on a hand-made experiment (seconds).
add_test(NAME manifest_tools COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_manifest.py -v)
set_tests_properties(manifest_tools PROPERTIES LABELS sim
                     ENVIRONMENT "ABRODS_BIN=$<TARGET_FILE:abrods>")
