# cogddn::studio — the Dear ImGui desktop studio: a view model without GL (tested without a
# window), thin ImGui panels over it, and the GLFW platform glue. Dear ImGui is Debian's
# libimgui-dev: a static library with the GLFW and OpenGL 3 backends compiled in; the
# OpenGL 3 backend loads libGL itself (its embedded gl3w loader), so nothing links -lGL.
find_library(IMGUI_LIBRARY NAMES imgui)
find_path(IMGUI_INCLUDE_DIR NAMES imgui.h PATH_SUFFIXES imgui)
# Debian's imgui leaves stb_truetype / stb_rectpack to libstb-dev's library.
find_library(STB_LIBRARY NAMES stb)
if(NOT IMGUI_LIBRARY OR NOT IMGUI_INCLUDE_DIR OR NOT STB_LIBRARY)
  message(STATUS "studio: Dear ImGui (libimgui-dev) not found; cogddn-studio is not built")
  return()
endif()

# Imported, so its headers are SYSTEM includes and -Werror applies to our code only.
add_library(cogddn_imgui STATIC IMPORTED GLOBAL)
set_target_properties(cogddn_imgui PROPERTIES
  IMPORTED_LOCATION ${IMGUI_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES "${IMGUI_INCLUDE_DIR};${IMGUI_INCLUDE_DIR}/backends"
  INTERFACE_LINK_LIBRARIES "${STB_LIBRARY};PkgConfig::GLFW3;${CMAKE_DL_LIBS}")

file(GLOB_RECURSE studio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER studio_sources EXCLUDE REGEX "/studio/(app|main)\\.cpp$")
add_library(cogddn_studio_lib STATIC ${studio_sources})
target_include_directories(cogddn_studio_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cogddn_studio_lib
  PUBLIC cogddn_sim_glfw cogddn_sim cogddn_core cogddn_imgui
  PRIVATE cogddn_warnings)

add_executable(cogddn-studio
  ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/app.cpp)
target_link_libraries(cogddn-studio PRIVATE cogddn_studio_lib cogddn_agent_flags CLI11::CLI11 cogddn_warnings)
