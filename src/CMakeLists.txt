# Targets, in dependency order (STYLE.md 1.1); arrows point down only:
#   rr_common (status/diag, trajectory contract, 4x4 math, clock; libm only)
#   <- rr_io (trajectory CSV, import maps, PNG, safe writes; no simulator) and rr_sim (models,
#      libm only) <- rr_scene (scenes, .tir, sweep files, summaries; built from src/io, on rr_io
#      and rr_sim) and rr_view (no GL)
#   <- rr_render (OSMesa, assimp), rr_hud (cairo; rr_common only), rr_plot (cairo),
#      rr_compare, rr_video, rr_sweep (no GL) <- rr_replay (trajectory -> frames) <- rollreplay (CLI)
# Each target includes its own src/ folder and the public headers (include/rollreplay), nothing
# else (tests/check_layering.cmake).
foreach(mod common sim io sweep view hud render plot compare video replay cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${mod}/CMakeLists.txt)
    add_subdirectory(${mod})
  endif()
endforeach()
