// Initial parameters as PyTorch's defaults for Linear and Conv2d: every weight and bias
// uniform in ±1/√fan_in (kaiming_uniform with a = √5 gives this bound for the weights;
// the biases use it as torch.nn.Linear does).
#pragma once

#include <vector>
#include <vn/rng.hpp>

#include "layer.hpp"

namespace vn::nn {

void init_default(const std::vector<Parameter*>& parameters, Rng& rng);

}  // namespace vn::nn
