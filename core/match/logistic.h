// The logistic function the match models share: the linear model's one-vs-rest loss and
// the calibration on top of it.
#pragma once

#include <cmath>

namespace cogddn::core {

// 1 / (1 + e^-z), written so that neither branch overflows for large |z|.
inline double sigmoid(double z) {
  if (z >= 0) return 1 / (1 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1 + e);
}

}  // namespace cogddn::core
