// Target networks: the soft (Polyak) update θ′ ← τ·θ + (1 − τ)·θ′ of Algorithm 2, lines
// 24-27, and the hard copy that starts a target equal to its network (Algorithm 1, line 8).
#pragma once

#include <vector>

#include "layer.hpp"

namespace vn::nn {

// Both lists as a network's parameters(); throws vn::Error if their shapes differ.
void polyak_update(const std::vector<Parameter*>& target, const std::vector<Parameter*>& source, float tau);
void copy_parameters(const std::vector<Parameter*>& target, const std::vector<Parameter*>& source);

}  // namespace vn::nn
