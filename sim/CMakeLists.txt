# cogddn::sim — houses, generator, navigation, rendering; implements core's Environment.
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The GLFW window context is its own library: the CLI and the server must not need libGL.
list(FILTER sim_sources EXCLUDE REGEX "/render/glfw/")
add_library(cogddn_sim STATIC ${sim_sources})
target_include_directories(cogddn_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cogddn_sim
  PUBLIC cogddn_core
  PRIVATE cogddn_warnings ZLIB::ZLIB PkgConfig::OSMESA PkgConfig::LIBZIP meshoptimizer::meshoptimizer
          tinyobjloader::tinyobjloader ${OpenCV_LIBS} Eigen3::Eigen)
target_include_directories(cogddn_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

if(TARGET PkgConfig::GLFW3)
  add_library(cogddn_sim_glfw STATIC ${CMAKE_CURRENT_SOURCE_DIR}/render/glfw/glfw_context.cpp)
  target_link_libraries(cogddn_sim_glfw PUBLIC cogddn_sim PkgConfig::GLFW3 PRIVATE cogddn_warnings)
endif()
