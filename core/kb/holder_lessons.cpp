#include "core/kb/holder_lessons.h"

#include <algorithm>

namespace cogddn::core {

namespace {

constexpr const char* kHolderPrefix = "holder:";
constexpr const char* kWantedPrefix = "wanted:";
// How many of the approaches evidence drew on are listed (the latest).
constexpr size_t kShown = 4;

}  // namespace

std::string holder_tag(const std::string& receptacle) {
  return kHolderPrefix + receptacle;
}

std::string wanted_tag(const std::string& category) {
  return kWantedPrefix + category;
}

std::optional<HolderOutcome> holder_outcome_of(const KbEntry& e) {
  if (!has_tag(e, kHolderTag)) return std::nullopt;
  const bool paid = has_tag(e, kHolderPaidTag);
  if (!paid && !has_tag(e, kHolderUnpaidTag)) return std::nullopt;
  auto receptacle = tag_value(e, kHolderPrefix);
  auto wanted = tag_value(e, kWantedPrefix);
  if (!receptacle || !wanted) return std::nullopt;
  return HolderOutcome{*receptacle, *wanted, paid};
}

HolderLessons::HolderLessons(const std::vector<std::shared_ptr<const KbEntry>>& entries) {
  for (const auto& e : entries)
    if (e) add(*e);
}

void HolderLessons::add(const KbEntry& e) {
  const std::optional<HolderOutcome> o = holder_outcome_of(e);
  if (!o) return;
  for (const std::string& wanted : {o->wanted, std::string()}) {
    Tries& t = tries_[{e.situation.perception, o->receptacle, wanted}];
    (o->paid ? t.paid : t.unpaid)++;
    t.entries.push_back(e.id);
  }
  ++size_;
}

HolderEvidence HolderLessons::evidence(const std::string& perception, const std::string& receptacle,
                                       const std::string& wanted, int min_tries) const {
  HolderEvidence out;
  for (const std::string& key : {wanted, std::string()}) {
    auto it = tries_.find({perception, receptacle, key});
    if (it == tries_.end() || it->second.paid + it->second.unpaid < min_tries) continue;
    const Tries& t = it->second;
    out.paid = t.paid;
    out.unpaid = t.unpaid;
    out.per_category = !key.empty();
    // The latest first: ids grow as entries are written.
    std::vector<int64_t> ids = t.entries;
    std::sort(ids.begin(), ids.end(), [](int64_t a, int64_t b) { return a > b; });
    ids.resize(std::min(ids.size(), kShown));
    out.entries = std::move(ids);
    break;
  }
  return out;
}

std::vector<HolderVerdict> HolderLessons::seldom_paid(const std::string& perception,
                                                      const std::vector<std::string>& visible,
                                                      const std::string& wanted, int min_tries,
                                                      double min_paid) const {
  std::vector<HolderVerdict> out;
  for (const std::string& c : visible) {
    if (std::any_of(out.begin(), out.end(), [&](const auto& v) { return v.receptacle == c; }))
      continue;
    HolderEvidence ev = evidence(perception, c, wanted, min_tries);
    if (ev.count() > 0 && ev.paid_rate() < min_paid) out.push_back({c, std::move(ev)});
  }
  return out;
}

}  // namespace cogddn::core
