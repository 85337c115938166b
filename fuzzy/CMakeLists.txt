# The fuzzy stage: Mamdani engine, FLL/FIS/FCL I/O, fitting from a dataset.
file(GLOB_RECURSE FUZZY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(FUZZY_SOURCES)
  add_library(swerve_fuzzy STATIC ${FUZZY_SOURCES})
else()
  add_library(swerve_fuzzy INTERFACE)
endif()
target_include_directories(swerve_fuzzy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swerve_fuzzy PUBLIC swerve_generator)
