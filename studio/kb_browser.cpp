#include "studio/kb_browser.h"

#include <algorithm>

namespace cogddn::studio {

KbBrowser::KbBrowser(core::KbStore& store, int page_size)
    : store_(store), page_size_(std::clamp(page_size, 1, core::kMaxListLimit)) {}

core::KbQuery KbBrowser::query() const {
  core::KbQuery q;
  q.text = filter.text;
  q.category = filter.category;
  q.tag = filter.tag;
  q.source = filter.source;
  q.process = filter.process;
  q.newest_first = filter.newest_first;
  q.page = page_;
  q.limit = page_size_;
  return q;
}

void KbBrowser::refresh() {
  if (!(filter == applied_)) page_ = 1;
  applied_ = filter;
  auto page = store_.list(query());
  if (!page) {
    error_ = page.error().message();
    result_ = {};
    return;
  }
  error_.clear();
  result_ = std::move(page).value();
  // Entries deleted elsewhere can leave us past the last page.
  if (result_.entries.empty() && page_ > 1 && page_ > page_count()) {
    page_ = page_count();
    refresh();
  }
}

void KbBrowser::set_page(int page) {
  page_ = std::clamp(page, 1, std::max(1, page_count()));
  refresh();
}

int KbBrowser::page_count() const {
  return int(std::max<int64_t>(1, (result_.total + page_size_ - 1) / page_size_));
}

}  // namespace cogddn::studio
