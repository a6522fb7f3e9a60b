#include "sim/perception_data/detector_check.h"

#include <fstream>
#include <iterator>

#include "core/catalog/category_table.h"
#include "core/reason/openai/request_hash.h"
#include "sim/house/generator.h"

namespace cogddn::sim {

std::string category_table_sha256() {
  std::ifstream in(core::assets_dir() + "/categories.json", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return core::sha256_hex(text);
}

core::Result<CheckedDetector> load_checked_detector(const std::string& dir, bool hidden_objects) {
  auto model = core::load_detector_model(dir.empty() ? core::builtin_detector_dir() : dir);
  if (!model) return model.error();
  CheckedDetector out;
  out.model = std::move(model).value();
  out.differences = core::fingerprint_differences(
      *out.model, {hidden_objects ? kGeneratorVersion : 1, category_table_sha256()});
  return out;
}

}  // namespace cogddn::sim
