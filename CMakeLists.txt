cmake_minimum_required(VERSION 3.25)
project(swerve VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SWERVE_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SWERVE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SWERVE_WITH_PAGMO "Build the pagmo2 comparison benchmark (benchmark-only dependency)" ON)
option(SWERVE_FUZZ "Build the libFuzzer targets fuzz/fuzz_* (clang; everything built with ASan + UBSan)" OFF)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(fmt REQUIRED)
# The C API only: swerve uses no C++ HDF5 class, and linking libhdf5_cpp
# registers its own exit-time H5close, which crashes (SIGSEGV in
# H5F__close_cb) on a file whose flush failed, e.g. on a full disk, even
# with H5dont_atexit (generator/io/h5.cpp).
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# NLopt's local optimisers polish a search's result (its C API). By
# pkg-config: Debian ships two CMake packages named NLopt (C and C++).
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
# xsimd is header-only; its CMake package drags in a link to xtl, which Debian ships headers-only.
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)
include(cmake/sanitize.cmake)

# The git commit goes into every dataset so a file names the code that made it.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE SWERVE_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SWERVE_GIT_COMMIT)
  set(SWERVE_GIT_COMMIT "unknown")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(SWERVE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWERVE_FUZZ=ON needs clang (libFuzzer): configure a fresh build directory with "
                        "CC=clang CXX=clang++ (found ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER})")
  endif()
  # Coverage and sanitizers in every library the targets link, so the fuzzer
  # sees swerve's branches; any UBSan report aborts (a finding, not a warning).
  # -O1 and line tables only: a sanitized build of the whole library is slow to compile.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(generator)
add_subdirectory(fuzzy)
if(NOT SWERVE_FUZZ)  # a fuzz build is the libraries and fuzz/ only
  add_subdirectory(cli)
endif()
add_subdirectory(fuzz)

if(SWERVE_BUILD_TESTS AND NOT SWERVE_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWERVE_BUILD_BENCH AND NOT SWERVE_FUZZ)
  add_subdirectory(bench)
endif()
