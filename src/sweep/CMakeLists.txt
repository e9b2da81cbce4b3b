# rr_sweep: design studies (expansion, input hashes, threaded runner, shards, resume, merge,
# threshold search, results table, Slurm job scripts). No GL: rr_sim, rr_scene (scenes, sweep
# files, summaries), rr_io (libcsv, nettle), json-c and pthreads only.
pkg_check_modules(JSONC REQUIRED IMPORTED_TARGET json-c)
file(GLOB RR_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(rr_sweep STATIC ${RR_SWEEP_SOURCES})
target_include_directories(rr_sweep PUBLIC ${RR_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${RR_CSV_INCLUDE_DIR})
target_link_libraries(rr_sweep PUBLIC rr_scene rr_io rr_sim rr_common PkgConfig::JSONC Threads::Threads
  rr_sanitize PRIVATE rr_warnings)
