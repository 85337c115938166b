find_package(Catch2 REQUIRED)
include(Catch)
# Every tests/*.cpp is part of one Catch2 executable; ctest sees each TEST_CASE.
# Tags become ctest labels' source: [slow] cases are excluded from the default run
# by tests/CMakeLists (see below) and run with `ctest -L slow`.
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(swerve_tests ${TEST_SOURCES})
target_link_libraries(swerve_tests PRIVATE swerve_generator swerve_fuzzy Catch2::Catch2)
target_compile_definitions(swerve_tests PRIVATE
  SWERVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SWERVE_BINARY="$<TARGET_FILE:swerve>")
add_dependencies(swerve_tests swerve)
catch_discover_tests(swerve_tests TEST_SPEC "~[slow]" PROPERTIES LABELS unit)
catch_discover_tests(swerve_tests TEST_SPEC "[slow]" TEST_PREFIX "slow:" PROPERTIES LABELS slow)
# The plot scripts on real `swerve solve`/`generate` outputs (Debian's python3 with h5py and matplotlib).
add_test(NAME analysis_plots COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_analysis.py $<TARGET_FILE:swerve>)
set_tests_properties(analysis_plots PROPERTIES LABELS unit)
