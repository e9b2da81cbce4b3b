# The two targets built from src/io (read by src/io/CMakeLists.txt and tests/check_layering.cmake):
#   rr_scene: the files in the simulator's types (scenes, .tir, sweep files, run summaries;
#             rollreplay/rr_scene.h), above rr_io and rr_sim;
#   rr_io:    every other file (safe writes, locks, trajectory CSV, import maps, PNG, the shared
#             libfyaml set-up; rollreplay/rr_io.h), on rr_common only.
set(RR_SCENE_GLOBS io_scene*.c io_scene*.h io_summary*.c io_sweep*.c io_tir*.c)
