# abrods.analysis against small hand-made sweeps with known answers (pytest, Debian's python3
# with python3-pandas and python3-scipy), run on the package as the build lays it out.
add_test(NAME analysis_package
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(analysis_package PROPERTIES LABELS sim
                     ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR};ABRODS_BIN=$<TARGET_FILE:abrods>")
