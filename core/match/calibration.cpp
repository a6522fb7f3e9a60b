#include "core/match/calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/match/logistic.h"

namespace cogddn::core {

std::vector<CalibrationRow> calibration_rows(const CategoryEvidence& e) {
  const size_t n = e.linear.size();
  const double best_linear = n ? *std::max_element(e.linear.begin(), e.linear.end()) : 0;
  const double best_description =
      n ? *std::max_element(e.description.begin(), e.description.end()) : 0;
  const double best_attribute = n ? *std::max_element(e.attribute.begin(), e.attribute.end()) : 0;
  std::vector<CalibrationRow> rows(n);
  for (size_t c = 0; c < n; ++c)
    rows[c] = {e.linear[c],        e.linear[c] - best_linear,
               e.neighbour_max[c], e.neighbour_vote[c],
               e.description[c],   e.description[c] - best_description,
               e.attribute[c],     e.attribute[c] - best_attribute,
               e.unknown};
  return rows;
}

Calibrator Calibrator::fit(const std::vector<CalibrationRow>& rows,
                           const std::vector<uint8_t>& labels, double ridge) {
  constexpr int d = kCalibrationFeatures + 1;
  Eigen::Matrix<double, d, 1> w = Eigen::Matrix<double, d, 1>::Zero();
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix<double, d, d> hessian = ridge * Eigen::Matrix<double, d, d>::Identity();
    Eigen::Matrix<double, d, 1> gradient = ridge * w;
    hessian(d - 1, d - 1) = 1e-9;  // the bias is not shrunk
    gradient(d - 1) = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      Eigen::Matrix<double, d, 1> x;
      for (int k = 0; k < kCalibrationFeatures; ++k) x(k) = rows[i][size_t(k)];
      x(d - 1) = 1;
      const double p = sigmoid(w.dot(x));
      gradient += (p - double(labels[i])) * x;
      hessian += std::max(p * (1 - p), 1e-12) * x * x.transpose();
    }
    const Eigen::Matrix<double, d, 1> step = hessian.ldlt().solve(gradient);
    w -= step;
    if (step.norm() < 1e-9) break;
  }
  Calibrator c;
  for (int k = 0; k < d; ++k) c.weights_[size_t(k)] = w(k);
  return c;
}

double Calibrator::probability(const CalibrationRow& row) const {
  double z = weights_[kCalibrationFeatures];
  for (int k = 0; k < kCalibrationFeatures; ++k) z += weights_[size_t(k)] * row[size_t(k)];
  return sigmoid(z);
}

}  // namespace cogddn::core
