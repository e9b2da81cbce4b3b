# rr_plot: report figures from trajectories (cairo: PNG, SVG, PDF), figure-set YAML (libfyaml),
# run summaries (json-c). No GL, no simulator (rr_io only).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(JSONC REQUIRED IMPORTED_TARGET json-c)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
file(GLOB RR_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(rr_plot STATIC ${RR_PLOT_SOURCES})
target_include_directories(rr_plot PUBLIC ${RR_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rr_plot PUBLIC rr_common rr_io PkgConfig::CAIRO PkgConfig::FONTCONFIG PkgConfig::JSONC rr_sanitize PRIVATE rr_warnings)
