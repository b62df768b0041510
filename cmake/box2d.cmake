# Box2D v3.1.1, built from source as a static library (Debian 12 packages only
# 2.4.1). The pinned upstream tarball in ../shared/deps is used when present,
# so machines without network build it; elsewhere the same tag is fetched.
include(FetchContent)
set(ABRODS_BOX2D_TARBALL "${PROJECT_SOURCE_DIR}/../shared/deps/box2d-3.1.1.tar.gz"
    CACHE FILEPATH "Pinned Box2D v3.1.1 source (git archive of the tag)")
set(ABRODS_BOX2D_SHA256 2aa9db9a9e6cd7454b759cb97971225d881b56516523000224b1858378e975d0)

# SSE2 unless the compiler's own target already has AVX2 (never -march=native:
# the build must run on every machine of its kind).
include(CheckCXXSourceCompiles)
check_cxx_source_compiles("#ifndef __AVX2__\n#error no AVX2\n#endif\nint main() { return 0; }"
                          ABRODS_TARGET_HAS_AVX2)
set(BOX2D_AVX2 ${ABRODS_TARGET_HAS_AVX2} CACHE BOOL "" FORCE)
if(ABRODS_TARGET_HAS_AVX2)
  set(ABRODS_BOX2D_SIMD "AVX2")
else()
  set(ABRODS_BOX2D_SIMD "SSE2")
endif()

set(BOX2D_SAMPLES OFF CACHE BOOL "" FORCE)
set(BOX2D_UNIT_TESTS OFF CACHE BOOL "" FORCE)
set(BOX2D_BENCHMARKS OFF CACHE BOOL "" FORCE)
set(BOX2D_DOCS OFF CACHE BOOL "" FORCE)
if(EXISTS "${ABRODS_BOX2D_TARBALL}")
  FetchContent_Declare(box2d URL "${ABRODS_BOX2D_TARBALL}" URL_HASH SHA256=${ABRODS_BOX2D_SHA256}
                       DOWNLOAD_EXTRACT_TIMESTAMP TRUE)
else()
  FetchContent_Declare(box2d GIT_REPOSITORY https://github.com/erincatto/box2d.git
                       GIT_TAG 8c661469c9507d3ad6fbd2fea3f1aa71669c2fe3)  # v3.1.1
endif()
# A sanitizer build (scripts/sanitize) instruments Box2D too, via CMAKE_C_FLAGS.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# EXCLUDE_FROM_ALL also drops upstream's install rules: Box2D is linked into
# the executables statically, so `cmake --install` has no reason to install its
# library and headers beside abrods (FetchContent_Declare's own
# EXCLUDE_FROM_ALL needs CMake 3.28; Debian 12 has 3.25).
FetchContent_GetProperties(box2d)
if(NOT box2d_POPULATED)
  FetchContent_Populate(box2d)
  add_subdirectory(${box2d_SOURCE_DIR} ${box2d_BINARY_DIR} EXCLUDE_FROM_ALL)
endif()
set(CMAKE_VERBOSE_MAKEFILE OFF)
# Box2D is C; its warnings are upstream's, not ours.
target_compile_options(box2d PRIVATE -w)
# Its headers are a dependency's: no warnings of ours (nor clang-tidy's) for them.
get_target_property(ABRODS_BOX2D_INCLUDES box2d INTERFACE_INCLUDE_DIRECTORIES)
set_target_properties(box2d PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${ABRODS_BOX2D_INCLUDES}")
