# The install rules (README, "Quick start"): run against this build tree.
add_test(NAME install_tools COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install_tools PROPERTIES LABELS sim)
