# The Python module's tests: pytest from Debian, the module from the build tree.
if(TARGET abrods_python)
  add_test(NAME python_module
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES LABELS sim
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR};ABRODS_BIN=$<TARGET_FILE:abrods>;ABRODS_SOURCE=${PROJECT_SOURCE_DIR}")
endif()
