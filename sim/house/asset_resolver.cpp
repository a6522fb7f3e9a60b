#include "sim/house/asset_resolver.h"

#include <cstdlib>

#include "core/common/json_view.h"

namespace cogddn::sim {

using core::Error;
using core::JsonError;
using core::JsonView;

core::Result<AssetDatabase> AssetDatabase::load(const std::string& path) {
  auto json = core::read_json_file(path);
  if (!json) return json.error();
  AssetDatabase db;
  try {
    JsonView root(*json, "");
    if (!root.is_object()) root.fail("expected {objectType: [asset, ...]}");
    for (auto it = json->begin(); it != json->end(); ++it) {
      JsonView list(it.value(), it.key());
      for (size_t i = 0; i < list.size(); ++i) {
        JsonView a = list.at(i);
        AssetInfo info;
        info.category = a.get("objectType") ? a["objectType"].str() : it.key();
        JsonView bb = a["boundingBox"];
        info.size_m = {bb["x"].number(), bb["y"].number(), bb["z"].number()};
        info.from_database = true;
        db.assets_[a["assetId"].str()] = info;
      }
    }
  } catch (const JsonError& e) {
    return e.error().within(path);
  }
  return db;
}

const AssetInfo* AssetDatabase::find(const std::string& asset_id) const {
  auto it = assets_.find(asset_id);
  return it == assets_.end() ? nullptr : &it->second;
}

core::Result<AssetInfo> AssetResolver::resolve(const std::string& asset_id) const {
  if (db_)
    if (const AssetInfo* info = db_->find(asset_id)) return *info;
  const core::Category* cat = table_->category_of_asset(asset_id);
  if (!cat)
    return Error{"", "unknown asset \"" + asset_id +
                         "\": no category fits its name (pass --asset-db with ProcTHOR's "
                         "asset-database.json)"};
  AssetInfo info{cat->name, cat->typical_size_m, false};
  // The project's own assets carry their variant: "<Name>_cg<k>".
  if (auto pos = asset_id.rfind("_cg");
      pos != std::string::npos && asset_id.substr(0, pos) == cat->name) {
    char* end = nullptr;
    const long k = std::strtol(asset_id.c_str() + pos + 3, &end, 10);
    if (end && *end == 0 && k >= 0 && size_t(k) < cat->variants_m.size()) {
      info.size_m = cat->variants_m[size_t(k)];
      info.from_database = true;
    } else {
      return Error{"", "asset \"" + asset_id + "\" names a variant the category table lacks"};
    }
  }
  return info;
}

}  // namespace cogddn::sim
