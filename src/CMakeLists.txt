find_package(box2d REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(GSL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)

# The default scene is models/periodic-19.3l.ini itself, compiled in, so that
# `abrods` with no flags and `abrods --config models/periodic-19.3l.ini` agree.
file(READ ${PROJECT_SOURCE_DIR}/models/periodic-19.3l.ini ABRODS_DEFAULT_SCENE)
configure_file(default_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/models/periodic-19.3l.ini)

add_library(abrods_core STATIC
  atomic_file.cpp
  contact_geometry.cpp
  export_lammps.cpp
  placement.cpp
  recorder.cpp
  render/png_render.cpp
  rod_shape.cpp
  scene.cpp
  sim.cpp
  spatial_order.cpp
  effects/registry.cpp
  effects/periodic_box.cpp
  effects/contact_projection.cpp
  effects/propulsion.cpp
  effects/rotational_diffusion.cpp
  effects/translational_diffusion.cpp
  effects/kick_noise.cpp
  effects/shuffling.cpp
  effects/run_and_tumble.cpp
  effects/turn.cpp
  effects/trap.cpp
  effects/walls.cpp
  observables/bulk_order.cpp
  observables/registry.cpp
  observables/png_frames.cpp
  observables/snapshot_xyz.cpp
  observables/trap_efficiency.cpp
  observables/trap_order.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp)
# Compiled into every program that links abrods_core (not archived in it: a
# static library member is not pulled in for a symbol only libbox2d needs).
target_sources(abrods_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/box2d_clock.cpp)
target_include_directories(abrods_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(abrods_core PUBLIC box2d::box2d Boost::program_options GSL::gsl PkgConfig::CAIRO)

add_executable(abrods main.cpp)
target_link_libraries(abrods PRIVATE abrods_core)
