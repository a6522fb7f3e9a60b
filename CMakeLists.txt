cmake_minimum_required(VERSION 3.25)
project(cogddn_studio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# Line tables only (-g1): backtraces and profiles keep file:line; the build is about a third
# faster than with full debug information.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")

option(COGDDN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(COGDDN_BUILD_BENCH "Build the Google Benchmark programs" ON)

# Warnings are errors in the project's own code only; third-party headers come in as SYSTEM.
add_library(cogddn_warnings INTERFACE)
target_compile_options(cogddn_warnings INTERFACE -Wall -Wextra -Werror)

find_package(PkgConfig REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs dnn)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(meshoptimizer REQUIRED)
find_package(tinyobjloader REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(GLFW3 IMPORTED_TARGET glfw3)
pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)
# libtorch (Debian's libtorch-dev) only for the detector's training tool (train/); optional.
find_package(Torch QUIET)
find_library(WORDNET_LIBRARY NAMES wordnet REQUIRED)
find_path(WORDNET_INCLUDE_DIR NAMES wn.h REQUIRED)

# Where the embedded defaults live when running from the build tree; COGDDN_ASSETS overrides.
set(COGDDN_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")
# The shared research data (tests and benchmarks only; the product never needs it).
set(COGDDN_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(web)
add_subdirectory(cli)
add_subdirectory(train)
if(TARGET PkgConfig::GLFW3)
  add_subdirectory(studio)
endif()

if(COGDDN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COGDDN_BUILD_TESTS)  # fuzz targets and their regression corpora (docs/reliability.md)
  add_subdirectory(fuzz)
endif()
if(COGDDN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
