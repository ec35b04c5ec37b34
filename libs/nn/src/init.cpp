#include "vn/nn/init.hpp"

#include <cmath>

namespace vn::nn {

void init_default(const std::vector<Parameter*>& parameters, Rng& rng) {
  for (Parameter* p : parameters) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(p->fan_in));
    for (Eigen::Index i = 0; i < p->value.size(); ++i) p->value(i) = static_cast<float>(rng.uniform(-bound, bound));
    p->grad.setZero();
  }
}

}  // namespace vn::nn
