// Turns a category's evidence into the probability that the category satisfies the demand:
// a logistic regression over a few evidence features (the classifier's score and its gap to
// the best, the nearest-instruction scores, the description and attribute similarities and
// their gaps to the best, and the share of the demand's words no training text used), fitted on
// held-out folds so that the probabilities are honest about instructions never trained on.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/match/base_scorer.h"

namespace cogddn::core {

constexpr int kCalibrationFeatures = 9;
using CalibrationRow = std::array<double, kCalibrationFeatures>;
// Where a row holds the neighbour score and the unknown-word share (the refusal gate reads them).
constexpr size_t kNeighbourMaxFeature = 2;
constexpr size_t kUnknownShareFeature = 8;

// One row per category, in table order.
std::vector<CalibrationRow> calibration_rows(const CategoryEvidence& evidence);

class Calibrator {
 public:
  // Newton's method on the ridge-regularised log-loss; labels are 1 when the category
  // is one of the instruction's answers.
  static Calibrator fit(const std::vector<CalibrationRow>& rows, const std::vector<uint8_t>& labels,
                        double ridge = 1e-3);
  double probability(const CalibrationRow& row) const;
  // Feature weights, then the bias.
  const std::array<double, kCalibrationFeatures + 1>& weights() const { return weights_; }
  void set_weights(const std::array<double, kCalibrationFeatures + 1>& w) { weights_ = w; }

 private:
  std::array<double, kCalibrationFeatures + 1> weights_{};
};

}  // namespace cogddn::core
