# SWERVE_SANITIZE=address|thread builds everything (libraries, CLI, tests,
# benches) with a sanitizer, for scripts/sanitize.sh. A separate build
# directory per sanitizer: the flags change every object file.
#   address: AddressSanitizer + UndefinedBehaviorSanitizer; any UB report
#            aborts the process (-fno-sanitize-recover), so a test fails on it.
#   thread:  ThreadSanitizer (the sweep, replay and solve paths that use TBB).
# -O1 and line tables keep the sanitized build and its run fast enough for CI
# while stack traces still name file and line.
set(SWERVE_SANITIZE "" CACHE STRING "Build with a sanitizer: address (ASan+UBSan) or thread (TSan); empty: none")
set_property(CACHE SWERVE_SANITIZE PROPERTY STRINGS "" address thread)
if(SWERVE_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
elseif(SWERVE_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=thread)
elseif(NOT SWERVE_SANITIZE STREQUAL "")
  message(FATAL_ERROR "SWERVE_SANITIZE must be address, thread or empty (got '${SWERVE_SANITIZE}')")
endif()
