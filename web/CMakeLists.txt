# cogddn_web: the HTTP/JSON API (cpp-httplib) and the browser studio it serves.
file(GLOB web_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The studio's files and the OpenAPI document become a generated source, so the server
# needs no files at run time.
file(GLOB web_static RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/static/*)
set(web_embedded ${web_static} api/openapi.json)
list(TRANSFORM web_embedded PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE web_embedded_paths)
set(web_embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/static_files_data.cpp)
add_custom_command(
  OUTPUT ${web_embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${web_embedded_cpp} -DBASE=${CMAKE_CURRENT_SOURCE_DIR}
          "-DFILES=${web_embedded}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  DEPENDS ${web_embedded_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  COMMENT "Embedding the web studio's files"
  VERBATIM)

add_library(cogddn_web STATIC ${web_sources} ${web_embedded_cpp})
target_include_directories(cogddn_web PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(cogddn_web PRIVATE COGDDN_VERSION="${PROJECT_VERSION}")
target_link_libraries(cogddn_web
  PUBLIC cogddn_sim cogddn_core PkgConfig::HTTPLIB
  PRIVATE cogddn_warnings ${OpenCV_LIBS})
target_include_directories(cogddn_web SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
