#include "sim/render/mesh_library.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>

#include "core/common/clock.h"
#include "core/common/json_view.h"
#include "core/common/rng.h"
#include "sim/render/mesh_cache.h"
#include "sim/render/mesh_import.h"
#include "sim/render/primitives.h"
#include "sim/render/sh3d_catalog.h"

namespace cogddn::sim {

namespace {

struct MappedModel {
  std::string archive;  // file name inside the furniture directory
  std::string id;
  Matrix3 extra_rotation = kIdentity3;
};

struct CategoryMapping {
  std::string primitive = "box";
  std::array<float, 3> rgb{0.6f, 0.6f, 0.6f};
  std::vector<MappedModel> models;
};

// assets/meshes.json: {"categories": {"Mug": {"primitive": "mug", "rgb": [r, g, b],
// "models": [{"archive": "...sh3f", "id": "...", "rotate_deg": [x, y, z]}]}}}
core::Result<std::map<std::string, CategoryMapping>> parse_mapping(const core::Json& json,
                                                                   const std::string& source) {
  std::map<std::string, CategoryMapping> out;
  try {
    const core::JsonView root(json, "");
    const core::JsonView categories = root["categories"];
    if (!categories.is_object()) categories.fail("expected an object of categories");
    for (const auto& [name, value] : categories.raw().items()) {
      const core::JsonView c(value, "categories." + name);
      CategoryMapping m;
      m.primitive = c["primitive"].str();
      const auto& kinds = primitive_kinds();
      if (!std::binary_search(kinds.begin(), kinds.end(), m.primitive))
        c["primitive"].fail("unknown primitive \"" + m.primitive + "\"");
      if (auto rgb = c.get("rgb")) {
        if (rgb->size() != 3) rgb->fail("expected [r, g, b]");
        for (size_t i = 0; i < 3; ++i) m.rgb[i] = float(rgb->at(i).number_in(0, 1));
      }
      if (auto models = c.get("models")) {
        for (size_t i = 0; i < models->size(); ++i) {
          const core::JsonView entry = models->at(i);
          MappedModel model;
          model.archive = entry["archive"].str();
          if (model.archive.find('/') != std::string::npos || model.archive.empty())
            entry["archive"].fail("expected an archive file name without a directory");
          model.id = entry["id"].str();
          if (auto r = entry.get("rotate_deg")) {
            if (r->size() != 3) r->fail("expected [x, y, z] degrees");
            model.extra_rotation =
                rotation_xyz_deg(r->at(0).number_in(-360, 360), r->at(1).number_in(-360, 360),
                                 r->at(2).number_in(-360, 360));
          }
          m.models.push_back(std::move(model));
        }
      }
      out.emplace(name, std::move(m));
    }
  } catch (const core::JsonError& e) {
    return e.error().within(source);
  }
  return out;
}

// Warnings go to stderr once per process, however many libraries (one per worker) load.
void log_once(const std::string& warning) {
  static std::mutex mutex;
  static std::set<std::string> seen;
  std::lock_guard lock(mutex);
  if (seen.insert(warning).second) std::cerr << "cogddn: meshes: " << warning << "\n";
}

struct ArchiveFile {
  std::string path;
  int64_t mtime_ns = 0;
  uint64_t size = 0;
};

std::optional<ArchiveFile> stat_archive(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  ArchiveFile f;
  f.path = path;
  f.mtime_ns = int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  f.size = uint64_t(st.st_size);
  return f;
}

Mesh unit_box() {
  auto box = make_primitive("box", {1, 1, 1}, {0.6f, 0.6f, 0.6f});
  return std::move(box.value());
}

}  // namespace

class MeshLibraryLoader {
 public:
  MeshLibraryLoader(const MeshLibrarySpec& spec, const core::CategoryTable& table)
      : spec_(spec),
        table_(table),
        cache_(spec.cache_dir.empty() ? default_cache_dir() : spec.cache_dir) {}

  std::shared_ptr<MeshLibrary> run() {
    const auto start = core::SteadyClock::now();
    lib_ = std::make_shared<MeshLibrary>();
    lib_->unknown_ = unit_box();

    const std::string mapping_path =
        spec_.mapping_path.empty() ? core::assets_dir() + "/meshes.json" : spec_.mapping_path;
    std::map<std::string, CategoryMapping> mapping;
    if (auto json = core::read_json_file(mapping_path); !json) {
      warn(json.error().message() + "; every category is drawn as a plain box");
    } else if (auto parsed = parse_mapping(*json, mapping_path); !parsed) {
      warn(parsed.error().message() + "; every category is drawn as a plain box");
    } else {
      mapping = std::move(*parsed);
    }
    for (const auto& [name, m] : mapping)
      if (!table_.find(name))
        warn(mapping_path + ": category \"" + name + "\" is not in the table");

    const bool models_possible = spec_.use_models && furniture_dir_usable();
    if (models_possible && !cache_.enabled())
      warn(
          "no cache directory (COGDDN_CACHE, XDG_CACHE_HOME and HOME are unset); every start "
          "imports the catalog models again");
    for (const core::Category& category : table_.all()) {
      auto it = mapping.find(category.name);
      if (it == mapping.end() && !mapping.empty())
        warn(mapping_path + ": no entry for category \"" + category.name + "\"; drawn as a box");
      const CategoryMapping m = it == mapping.end() ? CategoryMapping{} : it->second;
      MeshLibrary::Entry entry;
      entry.primitive_kind = m.primitive;
      auto primitive = make_primitive(m.primitive, category.typical_size_m, m.rgb);
      entry.primitive = primitive ? std::move(*primitive) : lib_->unknown_;
      if (models_possible)
        for (const MappedModel& model : m.models)
          if (auto mesh = model_mesh(category, model)) entry.models.push_back(std::move(*mesh));
      lib_->order_.push_back(category.name);
      lib_->entries_.emplace(category.name, std::move(entry));
    }
    lib_->stats_.load_ms = core::ms_since(start);
    return lib_;
  }

 private:
  void warn(const std::string& warning) {
    log_once(warning);
    lib_->warnings_.push_back(warning);
  }

  bool furniture_dir_usable() {
    std::error_code ec;
    if (!std::filesystem::is_directory(spec_.furniture_dir, ec)) {
      warn("furniture directory \"" + spec_.furniture_dir +
           "\" not found (install the Debian package sweethome3d-furniture); every category "
           "is drawn with its procedural primitive");
      return false;
    }
    return true;
  }

  // The archive's file facts, once per archive; nullopt (warned once) when missing.
  const std::optional<ArchiveFile>& archive_file(const std::string& name) {
    auto it = files_.find(name);
    if (it != files_.end()) return it->second;
    auto file = stat_archive(spec_.furniture_dir + "/" + name);
    if (!file)
      warn("archive \"" + spec_.furniture_dir + "/" + name +
           "\" not found; its models are replaced by primitives");
    return files_.emplace(name, file).first->second;
  }

  // The opened archive, once per archive; nullptr (warned once) when unreadable.
  const Sh3fArchive* archive(const ArchiveFile& file) {
    auto it = archives_.find(file.path);
    if (it != archives_.end()) return it->second ? &*it->second : nullptr;
    auto opened = Sh3fArchive::open(file.path);
    if (!opened) {
      warn(opened.error().message() + "; its models are replaced by primitives");
      archives_.emplace(file.path, std::nullopt);
      return nullptr;
    }
    for (const std::string& s : opened->catalog().skipped)
      log_once(file.path + ": catalog entry skipped: " + s);
    return &*archives_.emplace(file.path, std::move(*opened)).first->second;
  }

  std::optional<Mesh> model_mesh(const core::Category& category, const MappedModel& model) {
    const auto& file = archive_file(model.archive);
    if (!file) {
      ++lib_->stats_.failed;
      return std::nullopt;
    }
    const double largest =
        std::max({category.typical_size_m.x, category.typical_size_m.y, category.typical_size_m.z});
    ImportOptions options;
    options.triangle_budget = largest < spec_.small_object_size_m   ? spec_.small_triangle_budget
                              : largest < spec_.large_object_size_m ? spec_.medium_triangle_budget
                                                                    : spec_.large_triangle_budget;
    const int divisor = largest < spec_.small_object_size_m   ? 4
                        : largest < spec_.large_object_size_m ? 2
                                                              : 1;
    options.max_texture_px = std::max(1, spec_.max_texture_px / divisor);
    options.extra_rotation = model.extra_rotation;
    const std::string key =
        mesh_cache_key(file->path, file->mtime_ns, file->size, model.id, options);

    auto cached = cache_.load(key);
    if (!cached.problem.empty()) warn(cached.problem + "; re-importing");
    std::optional<ImportedModel> imported = std::move(cached.model);
    if (imported) {
      ++lib_->stats_.from_cache;
    } else {
      const Sh3fArchive* a = archive(*file);
      const CatalogEntry* entry = a ? a->catalog().find(model.id) : nullptr;
      if (a && !entry)
        warn(file->path + ": no catalog entry \"" + model.id + "\" (mapped for " + category.name +
             ")");
      if (!entry) {
        ++lib_->stats_.failed;
        return std::nullopt;
      }
      auto result = import_catalog_model(*a, *entry, options);
      if (!result) {
        warn(result.error().message() + "; " + category.name + " loses this model");
        ++lib_->stats_.failed;
        return std::nullopt;
      }
      ++lib_->stats_.imported;
      if (auto stored = cache_.store(key, *result); !stored && !cache_warned_) {
        warn(stored.error().message() + "; imported meshes are not cached");
        cache_warned_ = true;
      }
      imported = std::move(*result);
    }
    ModelCredit credit;
    credit.category = category.name;
    credit.archive = model.archive;
    credit.model_id = model.id;
    credit.name = imported->name;
    credit.creator = imported->creator;
    credit.license = imported->mesh.license;
    credit.triangles = imported->mesh.triangle_count();
    credit.source_triangles = imported->source_triangles;
    credit.notes = imported->notes;
    lib_->credits_.push_back(std::move(credit));
    return std::move(imported->mesh);
  }

  const MeshLibrarySpec& spec_;
  const core::CategoryTable& table_;
  MeshCache cache_;
  std::shared_ptr<MeshLibrary> lib_;
  std::map<std::string, std::optional<ArchiveFile>> files_;
  std::map<std::string, std::optional<Sh3fArchive>> archives_;
  bool cache_warned_ = false;
};

std::shared_ptr<const MeshLibrary> MeshLibrary::load(const MeshLibrarySpec& spec,
                                                     const core::CategoryTable& table) {
  return MeshLibraryLoader(spec, table).run();
}

std::shared_ptr<const MeshLibrary> MeshLibrary::primitives_only(const core::CategoryTable& table) {
  MeshLibrarySpec spec;
  spec.use_models = false;
  return load(spec, table);
}

const Mesh& MeshLibrary::mesh_for(const std::string& category, const std::string& object_id) const {
  auto it = entries_.find(category);
  if (it == entries_.end()) return unknown_;
  const Entry& e = it->second;
  if (e.models.empty()) return e.primitive;
  return e.models[core::hash_string(object_id) % e.models.size()];
}

const Mesh& MeshLibrary::primitive_for(const std::string& category) const {
  auto it = entries_.find(category);
  return it == entries_.end() ? unknown_ : it->second.primitive;
}

int MeshLibrary::model_count(const std::string& category) const {
  auto it = entries_.find(category);
  return it == entries_.end() ? 0 : int(it->second.models.size());
}

std::vector<std::string> MeshLibrary::categories_with_models() const {
  std::vector<std::string> out;
  for (const std::string& name : order_)
    if (model_count(name) > 0) out.push_back(name);
  return out;
}

std::vector<CategoryCoverage> MeshLibrary::coverage() const {
  std::vector<CategoryCoverage> out;
  for (const std::string& name : order_) {
    const Entry& e = entries_.at(name);
    CategoryCoverage row;
    row.category = name;
    row.primitive = e.primitive_kind;
    for (const Mesh& m : e.models) row.models.push_back(m.source);
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace cogddn::sim
