# Outputs checked by the programs users open them with: ASE for the XYZ
# trajectory, matplotlib's PNG reader for the rendered frames, LAMMPS for the
# export. Each test exits 77 (skipped, with the reason) when its reader is
# not installed; `scripts/deps --test` installs them all.
add_executable(xyz_reference xyz_reference.cpp)
target_link_libraries(xyz_reference PRIVATE abrods_core)

set(PY /usr/bin/python3)  # Debian's, which sees python3-ase; not a pyenv one
set(WORK ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME viz.xyz_ase.periodic_trap
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_xyz_ase.py $<TARGET_FILE:xyz_reference>
                 ${WORK}/xyz_periodic 4 --duration 3 --output.snapshot-every 1 --seed 7)
add_test(NAME viz.xyz_ase.circle_two_species
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_xyz_ase.py $<TARGET_FILE:xyz_reference>
                 ${WORK}/xyz_circle 1 --config /dev/null --box.type circle --box.diameter 6
                 --species A,RT --A.count 40 --RT.count 30 --duration 2 --seed 3)
set_tests_properties(viz.xyz_ase.periodic_trap viz.xyz_ase.circle_two_species
                     PROPERTIES LABELS viz SKIP_RETURN_CODE 77)

add_test(NAME viz.lammps_export.periodic_trap
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps_export.py $<TARGET_FILE:abrods>
                 ${WORK}/lammps_periodic 400)
add_test(NAME viz.lammps_export.scalloped_cell_two_species
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps_export.py $<TARGET_FILE:abrods>
                 ${WORK}/lammps_circle 400 --config /dev/null --box.type circle --box.diameter 6
                 --box.scallops 20 --species A,RT --RT.shape rt --A.count 40 --RT.count 30 --tau 20 --trap.theta 60
                 --trap.arm 2)
# Seed 2 places a rod against the notch behind the trap's apex.
add_test(NAME viz.lammps_export.small_trap_rod_at_notch
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps_export.py $<TARGET_FILE:abrods>
                 ${WORK}/lammps_notch 400 --trap.arm 2 --box.side 3.9 --seed 2)
set_tests_properties(viz.lammps_export.periodic_trap viz.lammps_export.scalloped_cell_two_species
                     viz.lammps_export.small_trap_rod_at_notch
                     PROPERTIES LABELS viz SKIP_RETURN_CODE 77)
# Scenes the deck cannot carry are refused before anything is written.
add_test(NAME viz.lammps_export.refusals
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps_refusals.py $<TARGET_FILE:abrods>
                 ${WORK}/lammps_refusals)
set_tests_properties(viz.lammps_export.refusals PROPERTIES LABELS viz)
# A deck run to its end, its trap's filling against abrods' own runs (8
# seeds): a small trap in the suite; the default scene, 300 s (~6 CPU-minutes
# of LAMMPS), behind the label long.
add_test(NAME viz.lammps_filling.small_trap
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps_filling.py $<TARGET_FILE:abrods>
                 ${WORK}/lammps_filling_small 8 600 --trap.arm 2 --box.side 3.9 --duration 60)
add_test(NAME viz.lammps_filling.default_scene
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps_filling.py $<TARGET_FILE:abrods>
                 ${WORK}/lammps_filling_default 8 3600)
set_tests_properties(viz.lammps_filling.small_trap PROPERTIES LABELS viz SKIP_RETURN_CODE 77
                     TIMEOUT 900)
set_tests_properties(viz.lammps_filling.default_scene PROPERTIES LABELS "viz;long"
                     SKIP_RETURN_CODE 77 TIMEOUT 7200)
# One LAMMPS run at a time: each takes a whole core.
set_tests_properties(viz.lammps_export.periodic_trap viz.lammps_export.scalloped_cell_two_species
                     viz.lammps_export.small_trap_rod_at_notch viz.lammps_filling.small_trap
                     viz.lammps_filling.default_scene PROPERTIES RESOURCE_LOCK lammps)

# A sparse walled box: no periodic images, few contacts over rod centres.
set(SPARSE --config /dev/null --box.type square --box.side 4 --species A,RT --A.count 15
    --RT.count 15 --duration 1 --seed 5)
add_test(NAME viz.png.species COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_png.py
         $<TARGET_FILE:abrods> ${WORK}/png_species species ${SPARSE})
add_test(NAME viz.png.orientation COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_png.py
         $<TARGET_FILE:abrods> ${WORK}/png_orientation orientation ${SPARSE})
set_tests_properties(viz.png.species viz.png.orientation PROPERTIES LABELS viz)

add_test(NAME viz.plot_scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots.sh
         ${PROJECT_SOURCE_DIR}/docs/plots $<TARGET_FILE:abrods> ${WORK}/plots)
set_tests_properties(viz.plot_scripts PROPERTIES LABELS viz)

# The GSD trajectory, read by Debian's python3-gsd (gsd.hoomd).
add_test(NAME viz.gsd.periodic_trap
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_gsd.py $<TARGET_FILE:xyz_reference>
                 ${WORK}/gsd_periodic 4 --duration 3 --output.gsd-every 1 --seed 7)
add_test(NAME viz.gsd.circle_rounded_and_stepped
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/check_gsd.py $<TARGET_FILE:xyz_reference>
                 ${WORK}/gsd_circle 1 --config /dev/null --box.type circle --box.diameter 6
                 --species A,RT --A.shape rounded --A.count 40 --RT.count 30 --duration 2 --seed 3)
set_tests_properties(viz.gsd.periodic_trap viz.gsd.circle_rounded_and_stepped
                     PROPERTIES LABELS viz SKIP_RETURN_CODE 77)
