# The `cogddn` command-line program: one file per command group.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cogddn ${cli_sources})
target_link_libraries(cogddn PRIVATE cogddn_web cogddn_sim cogddn_core cogddn_warnings CLI11::CLI11)
