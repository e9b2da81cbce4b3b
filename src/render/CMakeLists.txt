# rr_render: OpenGL 4.5 core through OSMesa (llvmpipe) or EGL, meshes through assimp, on top of
# rr_view. Neither GL library nor assimp is linked: the backends open libOSMesa.so.8 /
# libEGL.so.1 at renderer creation (dlopen) and resolve the GL entry points through them, and the
# mesh import opens libassimp.so.5 the same way, so a command that draws nothing never loads
# Mesa, LLVM or assimp. Only their headers are needed to build (and never link libGL: with
# -lGL first every GL call silently does nothing).
pkg_check_modules(OSMESA osmesa)
pkg_check_modules(EGL egl)
pkg_check_modules(ASSIMP IMPORTED_TARGET assimp)
# mesh simplification and vertex-cache order (Debian libmeshoptimizer-dev, its CMake package)
find_package(meshoptimizer QUIET)
if(NOT OSMESA_FOUND OR NOT EGL_FOUND OR NOT ASSIMP_FOUND OR NOT meshoptimizer_FOUND)
  message(STATUS "rr_render: osmesa, egl, assimp or meshoptimizer not found, renderer not built")
  return()
endif()
file(GLOB RR_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(rr_render STATIC ${RR_RENDER_SOURCES})
target_include_directories(rr_render PUBLIC ${RR_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${OSMESA_INCLUDE_DIRS} ${EGL_INCLUDE_DIRS}
  ${ASSIMP_INCLUDE_DIRS})
# the sonames opened at run time (Debian 12: libosmesa6, libegl1)
set(RR_OSMESA_SONAME "libOSMesa.so.8" CACHE STRING "OSMesa library the osmesa backend opens")
set(RR_EGL_SONAME "libEGL.so.1" CACHE STRING "EGL library the egl backend opens")
# assimp too is opened at the first mesh import (render_assimp.c), not linked (Debian 12:
# libassimp5): commands that import no mesh never load it and its C++ runtime
set(RR_ASSIMP_SONAME "libassimp.so.5" CACHE STRING "assimp library the mesh import opens")
target_compile_definitions(rr_render PRIVATE RR_ASSET_DIR="${RR_SOURCE_DIR}/assets"
  RR_OSMESA_SONAME="${RR_OSMESA_SONAME}" RR_EGL_SONAME="${RR_EGL_SONAME}"
  RR_ASSIMP_SONAME="${RR_ASSIMP_SONAME}")
target_link_libraries(rr_render PUBLIC rr_view rr_common Threads::Threads rr_sanitize
  ${CMAKE_DL_LIBS} PRIVATE meshoptimizer::meshoptimizer rr_warnings)
# the cairo overlay, when its module is in the tree
if(TARGET rr_hud)
  target_link_libraries(rr_render PUBLIC rr_hud)
  target_compile_definitions(rr_render PUBLIC RR_RENDER_HAVE_HUD=1)
endif()
