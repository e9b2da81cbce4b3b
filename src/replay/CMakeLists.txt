# rr_replay: trajectory -> frames pipeline (options with one set of defaults, the frame loop, the
# writer thread, frames.json / frames.csv, key frames, the video sink, progress). On top of the
# renderer (rr_render), the overlay (through rr_render), videos (rr_video) and file formats (rr_io).
if(NOT TARGET rr_render OR NOT TARGET rr_video)
  message(STATUS "rr_replay: needs rr_render and rr_video, not built")
  return()
endif()
pkg_check_modules(JSONC REQUIRED IMPORTED_TARGET json-c)
file(GLOB RR_REPLAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(rr_replay STATIC ${RR_REPLAY_SOURCES})
target_include_directories(rr_replay PUBLIC ${RR_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rr_replay PUBLIC rr_render rr_video rr_scene rr_io rr_view rr_sim rr_common Threads::Threads
  rr_sanitize PRIVATE PkgConfig::JSONC rr_warnings)
