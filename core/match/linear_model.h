// A multi-label linear classifier over sparse features, trained by SGD with L2 decay:
// one-vs-rest logistic regression (each category its own yes/no) or a softmax whose target
// spreads evenly over an example's categories. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <vector>

#include "core/match/features.h"

namespace cogddn::core {

enum class LinearLoss { OneVsRestLogistic, SoftTargetSoftmax };

struct LinearOptions {
  LinearLoss loss = LinearLoss::OneVsRestLogistic;
  int epochs = 20;
  double learning_rate = 1.0;  // initial step; decays as 1 / (1 + epoch)
  double l2 = 1e-5;            // per-example decay strength
  // weight of the positive side of each one-vs-rest problem (categories are rare)
  double positive_weight = 4.0;
  uint64_t seed = 1;
};

// A training example: features, the indices of its labels, and how much it counts.
struct LabelledVector {
  SparseVector features;
  std::vector<int> labels;
  double weight = 1.0;
};

class LinearModel {
 public:
  static LinearModel train(const std::vector<LabelledVector>& examples, size_t dimension,
                           int classes, const LinearOptions& options);
  // One raw score per class: a logit (one-vs-rest) or a log-probability (softmax).
  std::vector<double> scores(const SparseVector& x) const;
  int classes() const { return classes_; }

  void save(BinaryWriter& w) const;
  void load(BinaryReader& r);

 private:
  int classes_ = 0;
  size_t dimension_ = 0;
  LinearLoss loss_ = LinearLoss::OneVsRestLogistic;
  std::vector<float> weights_;  // dimension x classes, row-major by feature
  std::vector<double> bias_;
};

}  // namespace cogddn::core
