// The knowledge-base table: filters (text, source, process, category, tag), paging and the
// row the user picked. Reads go straight to the shared SQLite file (KbStore::list), so the
// table shows what the HTTP API and evaluations see.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/kb/store.h"

namespace cogddn::studio {

struct KbFilter {
  std::string text;      // in the description, reasoning or demand
  std::string category;  // one of the target categories
  std::string tag;
  std::optional<core::KbSource> source;
  std::optional<core::KbProcess> process;
  bool newest_first = true;
  bool operator==(const KbFilter&) const = default;
};

class KbBrowser {
 public:
  explicit KbBrowser(core::KbStore& store, int page_size = 25);

  // Edit, then refresh(); a filter change goes back to page 1.
  KbFilter filter;
  // Reads the current page again (after a filter change, or when the file changed).
  void refresh();
  // 1-based; clamped to the pages there are.
  void set_page(int page);
  int page() const { return page_; }
  int page_count() const;
  const core::KbPage& result() const { return result_; }
  // Why the last read failed ("" when it worked).
  const std::string& error() const { return error_; }
  // The query refresh() runs.
  core::KbQuery query() const;

 private:
  core::KbStore& store_;
  int page_size_;
  int page_ = 1;
  KbFilter applied_;
  core::KbPage result_;
  std::string error_;
};

}  // namespace cogddn::studio
