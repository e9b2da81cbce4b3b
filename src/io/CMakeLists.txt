# src/io: file formats at the edges, as two targets (targets.cmake says which file is whose).
# rr_io: safe writes, locks, trajectory CSV via libcsv, import maps and the libfyaml set-up, PNG
# via libpng (level 1 by io_png_rle.c, with zlib's CRC and Adler-32), SHA-256 via nettle; on
# rr_common only, so compare, plot and video do not pull the simulator in. rr_scene: scenes and
# sweep files (libfyaml), .tir files, run summaries (json-c); on rr_io and rr_sim.
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)
pkg_check_modules(JSONC REQUIRED IMPORTED_TARGET json-c)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
# libcsv (Debian libcsv-dev) ships no pkg-config file
find_path(RR_CSV_INCLUDE_DIR csv.h REQUIRED)
find_library(RR_CSV_LIBRARY csv REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)
file(GLOB RR_IO_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
set(RR_SCENE_SOURCES "")
foreach(g ${RR_SCENE_GLOBS})
  file(GLOB s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${g})
  list(APPEND RR_SCENE_SOURCES ${s})
endforeach()
list(FILTER RR_SCENE_SOURCES INCLUDE REGEX "\\.c$")
set(RR_IO_SOURCES ${RR_IO_ALL_SOURCES})
list(REMOVE_ITEM RR_IO_SOURCES ${RR_SCENE_SOURCES})

add_library(rr_io STATIC ${RR_IO_SOURCES})
target_include_directories(rr_io PUBLIC ${RR_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${RR_CSV_INCLUDE_DIR})
target_link_libraries(rr_io PUBLIC rr_common PkgConfig::FYAML PkgConfig::PNG PkgConfig::NETTLE
  PkgConfig::ZLIB ${RR_CSV_LIBRARY} rr_sanitize PRIVATE rr_warnings)

add_library(rr_scene STATIC ${RR_SCENE_SOURCES})
target_include_directories(rr_scene PUBLIC ${RR_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rr_scene PUBLIC rr_io rr_sim PkgConfig::FYAML PkgConfig::JSONC rr_sanitize
  PRIVATE rr_warnings)
