# Benchmarks are programs, not tests: each bench/*.cpp is one executable.
find_package(benchmark QUIET)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(Pagmo QUIET)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "pagmo" AND NOT (SWERVE_WITH_PAGMO AND Pagmo_FOUND))
    continue()
  endif()
  if(name MATCHES "fuzzylite|c_export")
    find_library(FUZZYLITE_LIB fuzzylite)
    if(NOT FUZZYLITE_LIB)
      continue()
    endif()
  endif()
  add_executable(${name} ${src})
  if(name STREQUAL "bench_sim")
    # The naive anchor: plain scalar code as a straightforward build compiles it.
    target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/anchor/single_track_anchor.cpp)
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/anchor/single_track_anchor.cpp
      PROPERTIES COMPILE_OPTIONS "-O2;-march=native")
  endif()
  if(name STREQUAL "bench_c_export")
    # The shipped learned rulebase as C (double and float), written by the
    # swerve binary itself at build time and compiled as plain C.
    set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
    set(fll ${PROJECT_SOURCE_DIR}/examples/replay/learned.fll)
    add_custom_command(
      OUTPUT ${gen}/learned_c.c ${gen}/learned_c.h ${gen}/learned_cf.c ${gen}/learned_cf.h
      COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
      COMMAND $<TARGET_FILE:swerve> export ${fll} -o ${gen}/learned_c.c
      COMMAND $<TARGET_FILE:swerve> export ${fll} -o ${gen}/learned_cf.c --c-real float
      DEPENDS swerve ${fll}
      COMMENT "swerve export: examples/replay/learned.fll as C")
    target_sources(${name} PRIVATE ${gen}/learned_c.c ${gen}/learned_cf.c)
    target_include_directories(${name} PRIVATE ${gen})
    target_compile_definitions(${name} PRIVATE SWERVE_LEARNED_FLL="${fll}")
  endif()
  target_link_libraries(${name} PRIVATE swerve_generator swerve_fuzzy CLI11::CLI11)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SWERVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(benchmark_FOUND)
    target_link_libraries(${name} PRIVATE benchmark::benchmark)
  endif()
  if(name MATCHES "pagmo")
    target_link_libraries(${name} PRIVATE Pagmo::pagmo)
  endif()
  if(name MATCHES "fuzzylite|c_export")
    target_link_libraries(${name} PRIVATE ${FUZZYLITE_LIB})
  endif()
endforeach()
