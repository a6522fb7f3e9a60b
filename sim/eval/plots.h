// The evaluation's charts as PNG images, drawn with OpenCV: the reflection curves (NSR, SPL
// and SSR per round with their 95 % intervals, the paper's reflection figure) and success
// per goal category.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/common/image.h"
#include "core/eval/aggregate.h"

namespace cogddn::sim {

// Three curves over the rounds, in percent, with interval bars. One round gives one point each.
core::Image plot_reflection_rounds(const std::vector<core::RoundMetrics>& rounds,
                                   const std::string& title);

// Horizontal bars: NSR per category (with intervals and episode counts), most frequent
// categories first, at most `max_categories` of them.
core::Image plot_category_success(const std::map<std::string, core::MetricBlock>& by_category,
                                  const std::string& title, size_t max_categories = 30);

}  // namespace cogddn::sim
