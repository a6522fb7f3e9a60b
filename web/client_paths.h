// File names that HTTP clients send. A client may only name files inside the server's data
// folder (--data) and run names inside the runs folder (--runs); nothing it sends can make
// the server read or write elsewhere. Generated houses ("gen:17") need no files at all.
#pragma once

#include <string>

#include "core/common/result.h"

namespace cogddn::web {

class ClientPaths {
 public:
  // `data_root` "" means clients may name no files.
  explicit ClientPaths(std::string data_root = "");

  // A file or folder inside the data folder (a relative path is relative to it); the
  // error names `field`.
  core::Result<std::string> data_path(const std::string& client_path,
                                      const std::string& field) const;
  // "gen:17" as is; "a.json" / "b.jsonl.gz#3" with the file part inside the data folder.
  core::Result<std::string> house_ref(const std::string& ref, const std::string& field) const;
  // "" as is (the embedded default); "file.json[:seen|:unseen]" inside the data folder.
  core::Result<std::string> instruction_spec(const std::string& spec,
                                             const std::string& field) const;
  // "gen:A-B" as is; a folder or collection file inside the data folder.
  core::Result<std::string> scenes(const std::string& spec, const std::string& field) const;

  const std::string& data_root() const { return data_root_; }

 private:
  std::string data_root_;
};

// A run name a client chose: letters, digits, '.', '_' and '-', at most 64, not starting
// with '.'; the error names `field`.
core::Status check_run_name(const std::string& name, const std::string& field);

}  // namespace cogddn::web
