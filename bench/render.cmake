# bench_render: renderer frames/s split by stage (not a test). Run from the source root:
#   build/bench/bench_render [--frames 60] [--repeat 3]
if(TARGET rr_replay AND TARGET rr_hud)
  add_executable(bench_render ${CMAKE_CURRENT_SOURCE_DIR}/bench_render.c)
  target_link_libraries(bench_render PRIVATE rr_replay rr_render rr_hud rr_io rr_warnings rr_sanitize)
endif()
# bench_mujoco: rollreplay against MuJoCo 2.2 (Debian libmujoco-dev) on the same 40k-triangle
# meshes, interleaved in one process (not a test): build/bench/bench_mujoco [--frames 20]
# (the library and header directly: Debian 12's mujocoConfig.cmake names /usr/include/libqhull_r,
# which only libqhull-dev installs, and CMake refuses the imported target without it)
find_library(RR_MUJOCO_LIB NAMES mujoco)
find_path(RR_MUJOCO_INC mujoco/mujoco.h)
find_package(PNG QUIET)
pkg_check_modules(RR_BENCH_OSMESA QUIET IMPORTED_TARGET osmesa)
if(TARGET rr_replay AND RR_MUJOCO_LIB AND RR_MUJOCO_INC AND PNG_FOUND AND RR_BENCH_OSMESA_FOUND)
  add_executable(bench_mujoco ${CMAKE_CURRENT_SOURCE_DIR}/bench_mujoco.c)
  # this program links libOSMesa itself (MuJoCo finds OSMesaGetProcAddress in the process);
  # rollreplay's renderer still opens it at run time
  target_include_directories(bench_mujoco PRIVATE ${RR_MUJOCO_INC})
  target_link_libraries(bench_mujoco PRIVATE rr_replay rr_render rr_io ${RR_MUJOCO_LIB} PNG::PNG
    PkgConfig::RR_BENCH_OSMESA m rr_warnings rr_sanitize)
else()
  message(STATUS "bench_mujoco: libmujoco-dev (or libpng, osmesa) not found, not built")
endif()
# bench_mesh: 720p frame time for the default, a 41k and a 255k body, full and simplified (not a
# test). Run from the source root: build/bench/bench_mesh [--frames 20]
if(TARGET rr_render)
  add_executable(bench_mesh ${CMAKE_CURRENT_SOURCE_DIR}/bench_mesh.c)
  target_link_libraries(bench_mesh PRIVATE rr_render rr_view rr_common rr_warnings rr_sanitize)
endif()
# bench_mesh_import: the default meshes loaded through the isolated child against in process
# (not a test): build/bench/bench_mesh_import [--repeat 21]
if(TARGET rr_render)
  add_executable(bench_mesh_import ${CMAKE_CURRENT_SOURCE_DIR}/bench_mesh_import.c)
  target_link_libraries(bench_mesh_import PRIVATE rr_render rr_view rr_common rr_warnings
    rr_sanitize)
endif()
