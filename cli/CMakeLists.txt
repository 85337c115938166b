# The `swerve` executable: one file per subcommand, registered in main.cpp.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(swerve ${CLI_SOURCES})
target_link_libraries(swerve PRIVATE swerve_generator swerve_fuzzy CLI11::CLI11)
