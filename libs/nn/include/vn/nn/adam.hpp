// vn::nn::Adam: Kingma & Ba's optimiser with bias correction, as torch.optim.Adam
// computes it (no weight decay, no amsgrad).
#pragma once

#include <cstdint>
#include <vector>

#include "layer.hpp"

namespace vn::nn {

class StateWriter;
class StateReader;

class Adam {
 public:
  struct Options {
    double lr = 1e-3;
    double beta1 = 0.9;
    double beta2 = 0.999;
    double eps = 1e-8;
  };

  Adam(std::vector<Parameter*> parameters, Options options);

  // One step along every parameter's grad.
  void step();

  std::int64_t steps() const { return t_; }

  // The moments and the step count.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  std::vector<Parameter*> parameters_;
  Options options_;
  std::vector<Matrix> m_, v_;  // first and second moment per parameter
  std::int64_t t_ = 0;
};

}  // namespace vn::nn
