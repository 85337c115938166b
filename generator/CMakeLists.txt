# The dataset generator: vehicle models, simulation, geometry, optimiser,
# objective, grid sweep and HDF5 I/O. One static library; the CLI and tests link it.
file(GLOB_RECURSE GENERATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swerve_generator STATIC ${GENERATOR_SOURCES})
target_include_directories(swerve_generator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swerve_generator PUBLIC Eigen3::Eigen TBB::tbb fmt::fmt
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json PkgConfig::NLOPT ${HDF5_LIBRARIES})
target_include_directories(swerve_generator PUBLIC ${HDF5_INCLUDE_DIRS} ${XSIMD_INCLUDE_DIR})
# Only version.cpp sees the commit, so a new commit recompiles one file.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/util/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "SWERVE_VERSION=\"${PROJECT_VERSION}\";SWERVE_GIT_COMMIT=\"${SWERVE_GIT_COMMIT}\"")
# Files named *_avx2.cpp and *_avx512.cpp hold the AVX2 and AVX-512
# instantiations of the batch kernels; they are only called after a run-time
# CPU check, so the rest stays baseline x86-64. No FMA contraction: the
# kernels then round identically (batch_kernel.hpp).
foreach(src ${GENERATOR_SOURCES})
  if(src MATCHES "_avx2\\.cpp$")
    set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
  elseif(src MATCHES "_avx512\\.cpp$")
    # GCC 12's AVX-512 headers trip its -Wuninitialized on their own _mm512_undefined_*.
    set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS
      "-mavx512f;-ffp-contract=off;-Wno-uninitialized;-Wno-maybe-uninitialized")
  endif()
endforeach()
