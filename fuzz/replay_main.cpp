// The default suite's side of a fuzz target: feeds every file of the given corpus folders
// (or single files) to LLVMFuzzerTestOneInput once, so inputs the fuzzer found stay
// regression tests in a build without libFuzzer. Exits non-zero when a folder is missing or
// holds nothing, so a mistyped path cannot pass.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
// Optional: a target that keeps state across inputs (threads among it) ends it here.
extern "C" __attribute__((weak)) void fuzz_target_teardown();

namespace {

std::vector<std::filesystem::path> inputs_of(const std::filesystem::path& where) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_regular_file(where)) return {where};
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(where, ec))
    if (e.is_regular_file()) files.push_back(e.path());
  // A stable order makes a failure name the same input on every run.
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR_OR_FILE...\n", argv[0]);
    return 2;
  }
  size_t total = 0;
  for (int i = 1; i < argc; ++i) {
    const std::vector<std::filesystem::path> files = inputs_of(argv[i]);
    if (files.empty()) {
      std::fprintf(stderr, "%s: no inputs\n", argv[i]);
      return 2;
    }
    for (const auto& file : files) {
      std::ifstream in(file, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
      // A heap copy of exactly the input's size, as libFuzzer passes it (ASan then sees overreads).
      std::vector<uint8_t> data(bytes.begin(), bytes.end());
      std::fprintf(stderr, "input %s (%zu bytes)\n", file.string().c_str(), data.size());
      LLVMFuzzerTestOneInput(data.data(), data.size());
      ++total;
    }
  }
  // Before exit() destroys the libraries' statics under any thread the target still runs.
  if (fuzz_target_teardown) fuzz_target_teardown();
  std::printf("%zu inputs replayed without a crash\n", total);
  return 0;
}
