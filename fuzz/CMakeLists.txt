# The fuzz entry points (entry_points.hpp) are a plain library: the unit test
# tests/test_fuzz_regressions.cpp and the libFuzzer targets call the same code.
add_library(swerve_fuzz_entry STATIC entry_points.cpp)
target_include_directories(swerve_fuzz_entry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swerve_fuzz_entry PUBLIC swerve_generator swerve_fuzzy)

# libFuzzer targets, one per kind of user input (SWERVE_FUZZ=ON, clang only;
# the top-level CMakeLists instruments every library with the sanitizers).
if(SWERVE_FUZZ)
  foreach(target grid vehicle csv fll h5)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE swerve_fuzz_entry)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
