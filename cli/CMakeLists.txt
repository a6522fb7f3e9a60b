# The `cogddn` command-line program: one file per command group.
# The agent flags (--agent, --reasoner, --perception, ...) are shared with the desktop studio.
add_library(cogddn_agent_flags STATIC ${CMAKE_CURRENT_SOURCE_DIR}/agent_flags.cpp)
target_include_directories(cogddn_agent_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cogddn_agent_flags PUBLIC cogddn_sim cogddn_core CLI11::CLI11 PRIVATE cogddn_warnings)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX "/cli/agent_flags\\.cpp$")
add_executable(cogddn ${cli_sources})
target_link_libraries(cogddn PRIVATE cogddn_agent_flags cogddn_web cogddn_sim cogddn_core cogddn_warnings CLI11::CLI11)
