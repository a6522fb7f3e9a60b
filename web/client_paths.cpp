#include "web/client_paths.h"

#include <cctype>
#include <filesystem>

#include "core/match/instruction_set.h"

namespace fs = std::filesystem;

namespace cogddn::web {

ClientPaths::ClientPaths(std::string data_root) : data_root_(std::move(data_root)) {}

core::Result<std::string> ClientPaths::data_path(const std::string& client_path,
                                                 const std::string& field) const {
  if (data_root_.empty())
    return core::Error{
        field,
        "the server reads no files for clients (start it with --data DIR to allow files in DIR)"};
  if (client_path.empty()) return core::Error{field, "must not be empty"};
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(data_root_, ec), ec);
  if (ec) return core::Error{field, "the server's data folder cannot be resolved"};
  fs::path p(client_path);
  if (p.is_relative()) p = root / p;
  const fs::path resolved = fs::weakly_canonical(p, ec);
  if (ec) return core::Error{field, "cannot resolve \"" + client_path + "\""};
  const fs::path rel = resolved.lexically_relative(root);
  if (rel.empty() || *rel.begin() == "..")
    return core::Error{field, "\"" + client_path + "\" is outside the server's data folder"};
  return resolved.string();
}

core::Result<std::string> ClientPaths::house_ref(const std::string& ref,
                                                 const std::string& field) const {
  if (ref.rfind("gen:", 0) == 0) return ref;
  const size_t hash = ref.rfind('#');
  const std::string file = hash == std::string::npos ? ref : ref.substr(0, hash);
  auto path = data_path(file, field);
  if (!path) return path.error();
  return *path + (hash == std::string::npos ? "" : ref.substr(hash));
}

core::Result<std::string> ClientPaths::instruction_spec(const std::string& spec,
                                                        const std::string& field) const {
  if (spec.empty()) return spec;
  auto [file, part] = core::split_part_spec(spec);
  auto path = data_path(file, field);
  if (!path) return path.error();
  return *path + (part ? ":" + *part : "");
}

core::Result<std::string> ClientPaths::scenes(const std::string& spec,
                                              const std::string& field) const {
  if (spec.rfind("gen:", 0) == 0) return spec;
  return data_path(spec, field);
}

core::Status check_run_name(const std::string& name, const std::string& field) {
  if (name.empty() || name.size() > 64) return core::Error{field, "must have 1 to 64 characters"};
  if (name.front() == '.') return core::Error{field, "must not start with '.'"};
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      return core::Error{field, "may only hold letters, digits, '.', '_' and '-'"};
  return core::Ok{};
}

}  // namespace cogddn::web
