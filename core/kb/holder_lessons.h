// What the analytic process learns of detours to receptacles. Exploring, the fast process
// goes closer to a receptacle that commonly holds what is wanted (the category table's
// placement rules); once that approach and the look around after it are over, the analytic
// process writes whether anything that satisfied the demand came into view: a holder entry
// (an explore situation, tags "holder", "holder-paid" or "holder-unpaid", "holder:Sofa" and
// "wanted:LightSwitch"). Before the next such detour the fast process asks how approaches
// to that receptacle went, for that category or else for anything, and looks around first
// where they seldom paid (docs/knowledge_base.md).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "core/kb/entry.h"

namespace cogddn::core {

inline constexpr const char* kHolderTag = "holder";
inline constexpr const char* kHolderPaidTag = "holder-paid";
inline constexpr const char* kHolderUnpaidTag = "holder-unpaid";

// "holder:Sofa" and "wanted:LightSwitch".
std::string holder_tag(const std::string& receptacle);
std::string wanted_tag(const std::string& category);

// A holder entry's receptacle, wanted category and outcome (nullopt: not a holder entry).
struct HolderOutcome {
  std::string receptacle, wanted;
  bool paid = false;
};
std::optional<HolderOutcome> holder_outcome_of(const KbEntry& entry);

struct HolderEvidence {
  int paid = 0, unpaid = 0;
  bool per_category = false;     // from approaches for the wanted category, else for anything
  std::vector<int64_t> entries;  // the latest approaches it drew on (a few)
  // (paid + 1) / (paid + unpaid + 2): no evidence says even odds
  double paid_rate() const { return (paid + 1.0) / (paid + unpaid + 2.0); }
  int count() const { return paid + unpaid; }
};

// A receptacle and how approaches to it went.
struct HolderVerdict {
  std::string receptacle;
  HolderEvidence evidence;
};

// The holder entries of a knowledge base, by perception, receptacle and wanted category.
class HolderLessons {
 public:
  HolderLessons() = default;
  explicit HolderLessons(const std::vector<std::shared_ptr<const KbEntry>>& entries);
  void add(const KbEntry& entry);

  // Approaches to `receptacle` for `wanted` once there are `min_tries` of them, else those
  // for anything; count() == 0 when neither has that many.
  HolderEvidence evidence(const std::string& perception, const std::string& receptacle,
                          const std::string& wanted, int min_tries) const;
  // The receptacles among `visible` whose approaches (evidence() with `min_tries`) paid at a
  // rate below `min_paid`, in the order first seen.
  std::vector<HolderVerdict> seldom_paid(const std::string& perception,
                                         const std::vector<std::string>& visible,
                                         const std::string& wanted, int min_tries,
                                         double min_paid) const;
  size_t size() const { return size_; }

 private:
  struct Tries {
    int paid = 0, unpaid = 0;
    std::vector<int64_t> entries;
  };
  std::map<std::tuple<std::string, std::string, std::string>, Tries> tries_;  // "" = anything
  size_t size_ = 0;
};

}  // namespace cogddn::core
