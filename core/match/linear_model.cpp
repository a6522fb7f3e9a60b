#include "core/match/linear_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

#include "core/common/binary_io.h"
#include "core/common/rng.h"
#include "core/match/logistic.h"

namespace cogddn::core {

LinearModel LinearModel::train(const std::vector<LabelledVector>& examples, size_t dimension,
                               int classes, const LinearOptions& options) {
  LinearModel m;
  m.classes_ = classes;
  m.dimension_ = dimension;
  m.loss_ = options.loss;
  const size_t c_count = size_t(classes);
  // W = scale * V keeps the L2 decay O(1) per step for sparse inputs
  std::vector<double> v(dimension * c_count, 0.0);
  double scale = 1.0;
  std::vector<double> bias(c_count, 0.0);
  std::vector<double> grad(c_count);
  std::vector<double> target(c_count);
  std::vector<size_t> order(examples.size());
  std::iota(order.begin(), order.end(), size_t(0));
  Rng rng(options.seed);

  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    rng.shuffle(std::span<size_t>(order));
    const double lr = options.learning_rate / (1.0 + epoch);
    for (size_t idx : order) {
      const LabelledVector& ex = examples[idx];
      if (ex.labels.empty() || ex.weight <= 0) continue;
      // scores
      for (size_t c = 0; c < c_count; ++c) grad[c] = bias[c];
      for (const auto& [f, x] : ex.features) {
        const double* row = &v[size_t(f) * c_count];
        const double xs = double(x) * scale;
        for (size_t c = 0; c < c_count; ++c) grad[c] += xs * row[c];
      }
      std::fill(target.begin(), target.end(), 0.0);
      for (int l : ex.labels) target[size_t(l)] = 1.0;
      // gradient of the loss w.r.t. each score, into grad
      if (options.loss == LinearLoss::OneVsRestLogistic) {
        for (size_t c = 0; c < c_count; ++c) {
          const double p = sigmoid(grad[c]);
          const double w = target[c] > 0 ? options.positive_weight : 1.0;
          grad[c] = w * (p - target[c]);
        }
      } else {
        const double share = 1.0 / double(ex.labels.size());
        const double top = *std::max_element(grad.begin(), grad.end());
        double sum = 0;
        for (size_t c = 0; c < c_count; ++c) sum += (grad[c] = std::exp(grad[c] - top));
        for (size_t c = 0; c < c_count; ++c) grad[c] = grad[c] / sum - target[c] * share;
      }
      const double step = lr * ex.weight;
      scale *= 1.0 - std::min(0.5, step * options.l2);
      for (const auto& [f, x] : ex.features) {
        double* row = &v[size_t(f) * c_count];
        const double k = step * double(x) / scale;
        for (size_t c = 0; c < c_count; ++c) row[c] -= k * grad[c];
      }
      for (size_t c = 0; c < c_count; ++c) bias[c] -= step * grad[c];
      if (scale < 1e-6) {
        for (double& w : v) w *= scale;
        scale = 1.0;
      }
    }
  }
  m.weights_.resize(v.size());
  for (size_t i = 0; i < v.size(); ++i) m.weights_[i] = float(v[i] * scale);
  m.bias_ = std::move(bias);
  return m;
}

void LinearModel::save(BinaryWriter& w) const {
  w.pod(classes_), w.pod(dimension_), w.pod(loss_);
  w.pods(weights_);
  w.pods(bias_);
}

void LinearModel::load(BinaryReader& r) {
  classes_ = r.pod<int>();
  dimension_ = r.pod<size_t>();
  loss_ = r.pod<LinearLoss>();
  weights_ = r.pods<float>();
  bias_ = r.pods<double>();
}

std::vector<double> LinearModel::scores(const SparseVector& x) const {
  const size_t c_count = size_t(classes_);
  std::vector<double> s(bias_.begin(), bias_.end());
  for (const auto& [f, value] : x) {
    if (f >= dimension_) continue;
    const float* row = &weights_[size_t(f) * c_count];
    for (size_t c = 0; c < c_count; ++c) s[c] += double(value) * row[c];
  }
  if (loss_ == LinearLoss::SoftTargetSoftmax) {
    const double top = *std::max_element(s.begin(), s.end());
    double sum = 0;
    for (double z : s) sum += std::exp(z - top);
    const double log_sum = top + std::log(sum);
    for (double& z : s) z -= log_sum;
  }
  return s;
}

}  // namespace cogddn::core
