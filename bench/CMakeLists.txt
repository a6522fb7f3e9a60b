# Google Benchmark programs: the figures of DESIGN.md are measured here, never in tests.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cogddn_sim cogddn_core cogddn_warnings benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE COGDDN_SHARED_DATA_DIR="${COGDDN_SHARED_DATA_DIR}")
endforeach()
# The HTTP benchmark drives the web server.
target_link_libraries(http_bench PRIVATE cogddn_web)
# The load benchmark drives the server with the reliability tests' flaky model (docs/reliability.md).
find_package(GTest REQUIRED)
target_link_libraries(load_bench PRIVATE cogddn_web GTest::gtest)
target_include_directories(load_bench PRIVATE ${PROJECT_SOURCE_DIR})
# The learned detector's benchmark pins OpenCV's thread count (one core).
target_include_directories(perception_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(perception_bench PRIVATE ${OpenCV_LIBS})
