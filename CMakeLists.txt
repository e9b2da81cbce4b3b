cmake_minimum_required(VERSION 3.20)
project(rollreplay VERSION 0.1.0 DESCRIPTION "Light-vehicle rollover simulator and headless renderer"
        LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RR_WERROR "Treat warnings as errors" OFF)
option(RR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (clang only; implies RR_SANITIZE): tools/fuzz.sh, tests/fuzz.cmake
option(RR_FUZZ "Build the libFuzzer targets of tests/fuzz (clang) instead of the tests" OFF)
if(RR_FUZZ)
  set(RR_SANITIZE ON)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(rr_warnings)
include(rr_sanitize)

# POSIX (fsync, rename, pthreads, popen) without GNU extensions.
add_compile_definitions(_POSIX_C_SOURCE=200809L)
# libm without errno: sqrt and friends inline; results are unchanged (IEEE, no fast-math).
add_compile_options(-fno-math-errno)

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_library(RR_LIBM m)

set(RR_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(RR_VERSION_STRING ${PROJECT_VERSION})

enable_testing()
add_subdirectory(src)
add_subdirectory(tests)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt AND NOT RR_FUZZ)
  add_subdirectory(bench)
endif()
