find_package(Threads REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(GSL REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/version.h @ONLY)

# The default scene is models/periodic-19.3l.ini itself, compiled in, so that
# `abrods` with no flags and `abrods --config models/periodic-19.3l.ini` agree.
file(READ ${PROJECT_SOURCE_DIR}/models/periodic-19.3l.ini ABRODS_DEFAULT_SCENE)
configure_file(default_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/models/periodic-19.3l.ini)

add_library(abrods_lib STATIC
  atomic_file.cpp
  style.cpp
  output_path.cpp
  box/circular_cell.cpp
  box/periodic.cpp
  box/registry.cpp
  box/square.cpp
  engine/box2d_engine.cpp
  engine/contact_query.cpp
  engine/engine_keys.cpp
  engine/periodic_images.cpp
  engine/task_pool.cpp
  export_lammps.cpp
  integrator.cpp
  keys/catalog.cpp
  keys/key.cpp
  placement.cpp
  recorder.cpp
  render/png_render.cpp
  rod_shape.cpp
  scene.cpp
  sim.cpp
  spatial_order.cpp
  effects/registry.cpp
  effects/noise_effect.cpp
  effects/propulsion.cpp
  effects/rotational_diffusion.cpp
  effects/translational_diffusion.cpp
  effects/kick_noise.cpp
  effects/shuffling.cpp
  effects/run_and_tumble.cpp
  effects/trap.cpp
  effects/walls.cpp
  observables/bulk_order.cpp
  observables/checkpoint.cpp
  observables/contact_overlap.cpp
  observables/report.cpp
  observables/registry.cpp
  observables/png_frames.cpp
  observables/snapshot_xyz.cpp
  observables/trajectory_gsd.cpp
  observables/trap_efficiency.cpp
  observables/trap_flux.cpp
  observables/plug_exchange.cpp
  observables/trap_order.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp)
target_include_directories(abrods_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# Box2D is private to the engine (engine/*.cpp): no other file includes it.
target_link_libraries(abrods_lib PUBLIC Boost::program_options GSL::gsl ZLIB::ZLIB PkgConfig::CAIRO Threads::Threads
                      PRIVATE box2d::box2d gsd)
# Styles register themselves from their own files (style.h), which nothing
# else references: every object of the library is linked, not only those a
# symbol pulls in.
add_library(abrods_core INTERFACE)
target_link_libraries(abrods_core INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,abrods_lib>")
set_source_files_properties(engine/box2d_engine.cpp PROPERTIES
                            COMPILE_DEFINITIONS ABRODS_BOX2D_SIMD="${ABRODS_BOX2D_SIMD}")

add_executable(abrods main.cpp)
target_link_libraries(abrods PRIVATE abrods_core)
# The sweep and threshold tools beside the simulator they drive (abrods-sweep
# looks for `abrods` in its own directory first).
install(TARGETS abrods RUNTIME DESTINATION bin COMPONENT tools)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/abrods-sweep ${PROJECT_SOURCE_DIR}/scripts/abrods-thetac
        DESTINATION bin COMPONENT tools)

# The Python package `abrods`: the module and abrods.analysis (python/CMakeLists.txt).
add_subdirectory(python)
