# The key tables through the binary (Debian's /usr/bin/python3, standard library only).
add_test(NAME key_tables COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_keys.py -v)
set_tests_properties(key_tables PROPERTIES LABELS sim
                     ENVIRONMENT "ABRODS_BIN=$<TARGET_FILE:abrods>")
