# Video module (label video): ffmpeg output checked with ffprobe, first decoded frame against the
# PNG, missing / failing ffmpeg, frames.csv, key frames against summary.json, sheet and grid
# pixels (synthetic 160x96 frames, no GL). ffmpeg and ffprobe come from the Debian package ffmpeg.
pkg_check_modules(RR_TEST_JSONC REQUIRED IMPORTED_TARGET json-c) # frames.json, summary.json
if(TARGET rr_video)
  rr_add_test(NAME test_video SOURCES test_video.c LIBS rr_video rr_io PkgConfig::RR_TEST_JSONC
    LABELS video unit
    TIMEOUT 120)
  if(TARGET rollreplay)
    add_dependencies(test_video rollreplay)
  endif()
endif()
# GL tests share the renderer tests' environment (pinned llvmpipe, LeakSanitizer suppression of
# libOSMesa's process-lifetime buffers; render.cmake).
if(DEFINED RR_RENDER_TEST_ENV)
  set(RR_VIDEO_GL_ENV ${RR_RENDER_TEST_ENV})
else()
  set(RR_VIDEO_GL_ENV "GALLIUM_DRIVER=llvmpipe")
endif()
# End to end through the CLI (grid, render --video / --ghost / key frames).
if(TARGET rr_video AND TARGET rr_render AND TARGET rollreplay)
  rr_add_test(NAME test_video_cli SOURCES test_video_cli.c LIBS rr_io PkgConfig::RR_TEST_JSONC
    LABELS video cli render
    TIMEOUT 180 ENV ${RR_VIDEO_GL_ENV})
  add_dependencies(test_video_cli rollreplay)
endif()
# The ghost vehicle, drawn by the renderer (rr_render_set_ghost).
if(TARGET rr_render)
  rr_add_test(NAME test_video_ghost SOURCES test_video_ghost.c LIBS rr_render LABELS video render
    TIMEOUT 60 ENV ${RR_VIDEO_GL_ENV})
endif()
