# The GSD C library (HOOMD-blue's trajectory format, read by OVITO, freud and
# Debian's python3-gsd 2.7.0), pinned to the tag that reader matches: the
# tarball in ../shared/deps when present, else the upstream tag.
include(FetchContent)
set(ABRODS_GSD_TARBALL "${PROJECT_SOURCE_DIR}/../shared/deps/gsd-2.7.0-c.tar.gz"
    CACHE FILEPATH "Pinned GSD 2.7.0 C sources (gsd/gsd.c, gsd/gsd.h)")
if(EXISTS "${ABRODS_GSD_TARBALL}")
  FetchContent_Declare(gsd URL "${ABRODS_GSD_TARBALL}"
                       URL_HASH SHA256=6721ec30502170566548fecf8e15244d48f5cf4d608ab2688b58cc9b484ed8d4
                       DOWNLOAD_EXTRACT_TIMESTAMP TRUE)
else()
  FetchContent_Declare(gsd GIT_REPOSITORY https://github.com/glotzerlab/gsd.git
                       GIT_TAG c7f30ba5c0df1ac7a9d78b73fbaeea8ab7ba72d5)  # v2.7.0
endif()
# Only the C library is wanted, not upstream's Python build: populate, then
# compile gsd.c here.
FetchContent_GetProperties(gsd)
if(NOT gsd_POPULATED)
  FetchContent_Populate(gsd)
endif()
add_library(gsd STATIC ${gsd_SOURCE_DIR}/gsd/gsd.c)
target_include_directories(gsd SYSTEM PUBLIC ${gsd_SOURCE_DIR})
set_target_properties(gsd PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(gsd PRIVATE -w)
