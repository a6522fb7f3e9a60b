// Where tests find the shared research data and the project's assets.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace cogddn::test {

// DDN's instruction splits and real ProcTHOR houses: $COGDDN_SHARED_DATA when set, else the
// folder CMake was configured with (../shared/data).
inline std::string shared_data_dir() {
  const char* dir = std::getenv("COGDDN_SHARED_DATA");
  return dir && *dir ? dir : COGDDN_SHARED_DATA_DIR;
}
inline bool has_shared_data() {
  return std::filesystem::is_directory(shared_data_dir());
}
inline std::string shared_data(const std::string& rel) {
  return shared_data_dir() + "/" + rel;
}
inline std::string asset(const std::string& rel) {
  return std::string(COGDDN_ASSETS_DIR) + "/" + rel;
}

}  // namespace cogddn::test

// The first statement of a test that reads the shared data: the test is skipped, with the
// reason, on a machine without it (the product itself never needs it).
#define COGDDN_NEEDS_SHARED_DATA()        \
  if (!::cogddn::test::has_shared_data()) \
  GTEST_SKIP() << "needs the shared research data in " << ::cogddn::test::shared_data_dir()
