// Finite-difference gradient checks for the NN toolkit's tests: the loss is Σ c ⊙ y for a
// fixed random c, so dL/dy = c, and each entry's central difference is compared with the
// gradient backward() wrote.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vn/nn/matrix.hpp>
#include <vn/rng.hpp>

namespace vn::test {

inline nn::Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng, double low = -1, double high = 1) {
  nn::Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m(i) = static_cast<float>(rng.uniform(low, high));
  return m;
}

// Uniform in ±[low, high]: away from 0, so a ReLU's kink is not inside a step of h < low.
inline nn::Matrix away_from_zero(Eigen::Index rows, Eigen::Index cols, Rng& rng, double low, double high) {
  nn::Matrix m = random_matrix(rows, cols, rng, low, high);
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (rng.uniform() < 0.5) m(i) = -m(i);
  }
  return m;
}

inline double weighted_sum(const nn::View& y, const nn::Matrix& c) {
  double sum = 0;
  for (Eigen::Index i = 0; i < y.size(); ++i) sum += double(y(i)) * double(c(i));
  return sum;
}

struct GradCheck {
  int entries = 0;
  int mismatches = 0;
  double worst = 0;  // largest |numeric − analytic| / (atol + rtol·|analytic|)
};

// Central differences of `loss` in every entry of `wrt` (perturbed in place and restored),
// compared with `analytic`: an entry matches when |numeric − analytic| ≤ atol + rtol·|analytic|.
inline GradCheck check_gradient(nn::Matrix& wrt, const nn::Matrix& analytic, const std::function<double()>& loss,
                                float h, double atol, double rtol) {
  GradCheck result;
  for (Eigen::Index i = 0; i < wrt.size(); ++i) {
    const float saved = wrt(i);
    wrt(i) = saved + h;
    const double up = loss();
    wrt(i) = saved - h;
    const double down = loss();
    wrt(i) = saved;
    const double numeric = (up - down) / (2.0 * double(h));
    const double error = std::abs(numeric - double(analytic(i))) / (atol + rtol * std::abs(double(analytic(i))));
    ++result.entries;
    if (error > 1) ++result.mismatches;
    result.worst = std::max(result.worst, error);
  }
  return result;
}

}  // namespace vn::test
