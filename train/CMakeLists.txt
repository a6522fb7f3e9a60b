# cogddn::train — the learned detector's training tool. Built only where libtorch is present
# (Debian's libtorch-dev); the run time needs none of it (OpenCV's dnn reads the weights).
if(NOT Torch_FOUND)
  message(STATUS "libtorch not found: cogddn-perception-train is not built")
  return()
endif()
add_library(cogddn_train STATIC detector_dataset.cpp torch_detector.cpp trainer.cpp)
target_include_directories(cogddn_train PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(cogddn_train SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(cogddn_train PUBLIC cogddn_core ${TORCH_LIBRARIES} ${OpenCV_LIBS}
  PRIVATE cogddn_warnings)
add_executable(cogddn-perception-train main.cpp)
target_link_libraries(cogddn-perception-train PRIVATE cogddn_train CLI11::CLI11 cogddn_warnings)
set_target_properties(cogddn-perception-train PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli)
