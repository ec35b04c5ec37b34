#include "vn/nn/adam.hpp"

#include <cmath>

#include "vn/nn/serialize.hpp"

namespace vn::nn {

Adam::Adam(std::vector<Parameter*> parameters, Options options)
    : parameters_(std::move(parameters)), options_(options) {
  for (const Parameter* p : parameters_) {
    m_.push_back(Matrix::Zero(p->value.rows(), p->value.cols()));
    v_.push_back(Matrix::Zero(p->value.rows(), p->value.cols()));
  }
}

// m ← β₁m + (1−β₁)g, v ← β₂v + (1−β₂)g², θ ← θ − (lr / (1−β₁ᵗ)) · m / (√v / √(1−β₂ᵗ) + ε).
void Adam::step() {
  ++t_;
  const auto t = static_cast<double>(t_);
  const auto b1 = static_cast<float>(options_.beta1), b2 = static_cast<float>(options_.beta2);
  const auto step_size = static_cast<float>(options_.lr / (1 - std::pow(options_.beta1, t)));
  const auto root_correction2 = static_cast<float>(std::sqrt(1 - std::pow(options_.beta2, t)));
  const auto eps = static_cast<float>(options_.eps);
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    auto g = parameters_[i]->grad.array();
    auto m = m_[i].array();
    auto v = v_[i].array();
    m = b1 * m + (1 - b1) * g;
    v = b2 * v + (1 - b2) * g.square();
    parameters_[i]->value.array() -= step_size * m / (v.sqrt() / root_correction2 + eps);
  }
}

void Adam::save(StateWriter& out) const {
  out.put(static_cast<std::uint64_t>(t_));
  for (std::size_t i = 0; i < m_.size(); ++i) {
    out.put(m_[i]);
    out.put(v_[i]);
  }
}

void Adam::load(StateReader& in) {
  t_ = static_cast<std::int64_t>(in.u64());
  for (std::size_t i = 0; i < m_.size(); ++i) {
    in.get(m_[i]);
    in.get(v_[i]);
  }
}

}  // namespace vn::nn
