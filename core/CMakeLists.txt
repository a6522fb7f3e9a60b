# cogddn::core — the CogDDN runtime. No GL, no UI, nothing from sim/.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(cogddn_core STATIC ${core_sources})
target_include_directories(cogddn_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(cogddn_core PRIVATE COGDDN_ASSETS_DIR="${COGDDN_ASSETS_DIR}")
target_link_libraries(cogddn_core
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE cogddn_warnings PkgConfig::HTTPLIB SQLite::SQLite3 ${OpenCV_LIBS} Eigen3::Eigen ${WORDNET_LIBRARY})
target_include_directories(cogddn_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${WORDNET_INCLUDE_DIR})
