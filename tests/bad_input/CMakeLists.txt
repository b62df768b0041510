# Bad input through the binary and the Python module (pytest from Debian):
# every case refused with exit 2 before any work, nothing written or touched.
add_test(NAME bad_input
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(bad_input PROPERTIES LABELS sim
                     ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR};ABRODS_BIN=$<TARGET_FILE:abrods>")
