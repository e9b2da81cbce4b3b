# I/O layer: atomic files, PNG, trajectory CSV (test_io); scenes, docs and summaries (test_scene).
rr_add_test(NAME test_io SOURCES test_io.c LIBS rr_io LABELS io unit)
rr_add_test(NAME test_scene SOURCES test_scene.c LIBS rr_scene LABELS io unit)
# Trajectories from other tools: import maps, units, reader options, SAE axes, scenes/import/.
rr_add_test(NAME test_import SOURCES test_import.c LIBS rr_scene LABELS io unit)
