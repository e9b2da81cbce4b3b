# Renderer tests (label render): pixels checked at 320x180, a few frames each.
# libOSMesa keeps its per-visual framebuffers for the life of the process (a fixed ~2 KB that
# OSMesaDestroyContext never frees): suppressed for LeakSanitizer, only inside libOSMesa.
file(WRITE ${CMAKE_BINARY_DIR}/lsan_osmesa.supp "leak:libOSMesa.so\nleak:libEGL_mesa.so\n")
set(RR_RENDER_TEST_ENV "GALLIUM_DRIVER=llvmpipe"
  "LSAN_OPTIONS=suppressions=${CMAKE_BINARY_DIR}/lsan_osmesa.supp")
if(TARGET rr_render)
  rr_add_test(NAME test_render SOURCES test_render.c LIBS rr_render LABELS render TIMEOUT 120
    ENV ${RR_RENDER_TEST_ENV})
  # EGL (surfaceless llvmpipe here) draws the same bytes as OSMesa
  rr_add_test(NAME test_render_egl SOURCES test_render_egl.c LIBS rr_render LABELS render
    TIMEOUT 120 ENV ${RR_RENDER_TEST_ENV})
endif()
if(TARGET rr_render AND TARGET rollreplay)
  rr_add_test(NAME test_render_cli SOURCES test_render_cli.c LABELS render cli TIMEOUT 180
    ARGS $<TARGET_FILE:rollreplay> ENV ${RR_RENDER_TEST_ENV})
endif()
# Another tool's trajectory rendered (import maps, units, SAE twin; test_import is the unit side).
if(TARGET rr_render AND TARGET rollreplay)
  rr_add_test(NAME test_import_cli SOURCES test_import_cli.c LABELS io render cli TIMEOUT 180
    ARGS $<TARGET_FILE:rollreplay> ENV ${RR_RENDER_TEST_ENV})
endif()
# render.angles end to end: trajectory metadata, HUD, key-frame captions, figures.
if(TARGET rr_render AND TARGET rr_video AND TARGET rr_plot AND TARGET rollreplay)
  rr_add_test(NAME test_angles SOURCES test_angles.c LIBS rr_video rr_io LABELS render cli video plot
    TIMEOUT 180 ARGS $<TARGET_FILE:rollreplay> ENV ${RR_RENDER_TEST_ENV})
endif()
# Meshes in any convention: axes given and guessed, STL paint, flat normals, own placement,
# simplification to the budget (issue 13).
if(TARGET rr_render AND TARGET rollreplay)
  rr_add_test(NAME test_mesh_prep SOURCES test_mesh_prep.c LIBS rr_io LABELS render cli TIMEOUT 300
    ARGS $<TARGET_FILE:rollreplay> ENV ${RR_RENDER_TEST_ENV})
endif()
# The rollover states end to end: CLI words, frames.csv, and a tip-over seen from above on its side.
if(TARGET rr_render AND TARGET rollreplay)
  rr_add_test(NAME test_rollover_cli SOURCES test_rollover_cli.c LIBS rr_io LABELS render cli sim
    TIMEOUT 240 ARGS $<TARGET_FILE:rollreplay> ENV ${RR_RENDER_TEST_ENV})
endif()
# Untrusted meshes (issue 14): crashing and runaway assimp imports are exit 2 naming the file and
# the signal or limit (the import runs in a child process with resource limits).
if(TARGET rr_render AND TARGET rollreplay)
  rr_add_test(NAME test_mesh_untrusted SOURCES test_mesh_untrusted.c LIBS rr_render
    LABELS render cli TIMEOUT 240 ARGS $<TARGET_FILE:rollreplay> ENV ${RR_RENDER_TEST_ENV})
  # every file of Debian's assimp-testmodels: 0 signals, 0 limits reached (skipped when absent)
  add_test(NAME test_mesh_sweep COMMAND test_mesh_untrusted sweep /usr/share/assimp/models
    WORKING_DIRECTORY ${RR_SOURCE_DIR})
  set_tests_properties(test_mesh_sweep PROPERTIES LABELS "render;slow" TIMEOUT 1200
    SKIP_RETURN_CODE 77 ENVIRONMENT "RR_SOURCE_DIR=${RR_SOURCE_DIR};${RR_RENDER_TEST_ENV}")
endif()
# The inset/overlay rule and the compact HUD on the default and SUV scenes (issue 15): layout
# and camera placement only, no frame drawn.
if(TARGET rr_replay AND TARGET rr_hud)
  rr_add_test(NAME test_overlay_rule SOURCES test_overlay_rule.c LIBS rr_replay rr_scene rr_io rr_sim
    LABELS render hud TIMEOUT 180 ENV ${RR_RENDER_TEST_ENV})
endif()
