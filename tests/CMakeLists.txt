find_package(Catch2 REQUIRED)
include(Catch)
# Every tests/*.cpp is part of one Catch2 executable; ctest sees each TEST_CASE.
# Tags become ctest labels' source: [slow] cases are excluded from the default run
# by tests/CMakeLists (see below) and run with `ctest -L slow`.
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(swerve_tests ${TEST_SOURCES})
target_link_libraries(swerve_tests PRIVATE swerve_generator swerve_fuzzy swerve_fuzz_entry Catch2::Catch2)
target_compile_definitions(swerve_tests PRIVATE
  SWERVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SWERVE_BINARY="$<TARGET_FILE:swerve>"
  SWERVE_C_COMPILER="${CMAKE_C_COMPILER}")
add_dependencies(swerve_tests swerve)
catch_discover_tests(swerve_tests TEST_SPEC "~[slow]" PROPERTIES LABELS unit)
catch_discover_tests(swerve_tests TEST_SPEC "[slow]" TEST_PREFIX "slow:" PROPERTIES LABELS slow)
# The plot scripts on real `swerve solve`/`generate` outputs (Debian's python3 with h5py and matplotlib).
add_test(NAME analysis_plots COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_analysis.py $<TARGET_FILE:swerve>)
set_tests_properties(analysis_plots PROPERTIES LABELS unit)
# scripts/same_content.py on small files: whole-file and per-case comparisons.
add_test(NAME same_content COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_same_content.py)
set_tests_properties(same_content PROPERTIES LABELS unit)
# The bad-input catalogue (tests/bad_input.toml): every entry run against the real binary, its exit
# code and exact message checked, and docs/bad-input.md checked to be its rendering.
add_test(NAME bad_input_catalogue COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py $<TARGET_FILE:swerve>)
set_tests_properties(bad_input_catalogue PROPERTIES LABELS unit TIMEOUT 300)
# A single-node Slurm cluster started by the test itself: the smoke grid as a
# 4-task job array, merged, equal to the unsharded run. Label `slurm`, not
# `unit`: it needs root and Slurm's packages (scripts/install-slurm.sh); .ci/run
# runs it after the unit tests. Exit 77 (no Slurm here) counts as skipped.
add_test(NAME slurm_array COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_array.sh $<TARGET_FILE:swerve>)
set_tests_properties(slurm_array PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600)
# GNU Octave's fuzzy-logic-toolkit reads the FIS exports unchanged and agrees with
# `swerve eval` within the two centroid rules' difference. Label `octave`, not
# `unit` (a minute, and Octave is not in install-deps.sh: scripts/install-octave.sh);
# .ci/run installs it and runs this. Exit 77 (no Octave here) counts as skipped.
add_test(NAME octave_fis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/octave/test_fis_octave.py $<TARGET_FILE:swerve>)
set_tests_properties(octave_fis PROPERTIES LABELS octave SKIP_RETURN_CODE 77 TIMEOUT 600)
