# The Python package `abrods` (docs/python.md), laid out in the build tree as it is installed,
# so that `python3 -c "import abrods"` and `import abrods.analysis` work in build/:
#   build/abrods/__init__.py    re-exports the extension (python/abrods/__init__.py)
#   build/abrods/_core*.so      the simulator, bound with pybind11 (module.cpp, trap.cpp)
#   build/abrods/__init__.pyi   its type stub (make_stub.py)
#   build/abrods/analysis/      the readings of sweeps (python/abrods/analysis/)
set(ABRODS_PACKAGE_SOURCE ${PROJECT_SOURCE_DIR}/python/abrods)
set(ABRODS_PACKAGE_DIR ${CMAKE_BINARY_DIR}/abrods)
# Relative to the install prefix: Debian's python3 reads lib/python3.X/dist-packages under
# /usr/local (not site-packages); elsewhere the interpreter's own layout.
execute_process(COMMAND ${PYTHON_EXECUTABLE} -c
                "import sysconfig as s; v = s.get_python_version(); print(f'lib/python{v}/dist-packages' if 'dist-packages' in s.get_path('platlib') else s.get_path('platlib', 'posix_prefix', {'platbase': ''}).lstrip('/'))"
                OUTPUT_VARIABLE ABRODS_PYTHON_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)

# The package's Python files, copied into the build tree when they change. The command-line
# tools (abrods-sweep, abrods-thetac, abrods-report) stand on them, so the tools component
# installs them too; without the extension, `import abrods` still works and names what is
# missing when the simulator is asked for.
file(GLOB_RECURSE ABRODS_PACKAGE_FILES CONFIGURE_DEPENDS RELATIVE ${ABRODS_PACKAGE_SOURCE}
     ${ABRODS_PACKAGE_SOURCE}/*.py)
set(copied)
foreach(f IN LISTS ABRODS_PACKAGE_FILES)
  add_custom_command(OUTPUT ${ABRODS_PACKAGE_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${ABRODS_PACKAGE_SOURCE}/${f} ${ABRODS_PACKAGE_DIR}/${f}
                     DEPENDS ${ABRODS_PACKAGE_SOURCE}/${f})
  list(APPEND copied ${ABRODS_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(abrods_package ALL DEPENDS ${copied})
# abrods-report (an experiment's tables and figures from its manifest) stands on the package alone.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/abrods-report DESTINATION bin COMPONENT tools)
foreach(component tools python)
  install(DIRECTORY ${ABRODS_PACKAGE_SOURCE}/ DESTINATION ${ABRODS_PYTHON_DIR}/abrods COMPONENT ${component}
          FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
endforeach()

if(ABRODS_BUILD_PYTHON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    pybind11_add_module(abrods_python module.cpp trap.cpp)
    set_target_properties(abrods_python PROPERTIES OUTPUT_NAME _core
                          LIBRARY_OUTPUT_DIRECTORY ${ABRODS_PACKAGE_DIR})
    target_link_libraries(abrods_python PRIVATE abrods_core)
    install(TARGETS abrods_python LIBRARY DESTINATION ${ABRODS_PYTHON_DIR}/abrods COMPONENT python)
    # The type stub for editors and type checkers, generated from the built
    # module (its keys and docstrings) so it cannot drift from it.
    add_custom_command(
      OUTPUT ${ABRODS_PACKAGE_DIR}/__init__.pyi
      COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR} ${PYTHON_EXECUTABLE}
              ${CMAKE_CURRENT_SOURCE_DIR}/make_stub.py ${ABRODS_PACKAGE_DIR}/__init__.pyi
      DEPENDS abrods_python abrods_package ${CMAKE_CURRENT_SOURCE_DIR}/make_stub.py
      COMMENT "Generating abrods/__init__.pyi")
    add_custom_target(abrods_stub ALL DEPENDS ${ABRODS_PACKAGE_DIR}/__init__.pyi)
    install(FILES ${ABRODS_PACKAGE_DIR}/__init__.pyi DESTINATION ${ABRODS_PYTHON_DIR}/abrods COMPONENT python)
  else()
    message(STATUS "pybind11 not found: the Python module is not built (apt install pybind11-dev)")
  endif()
endif()
