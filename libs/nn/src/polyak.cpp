#include "vn/nn/polyak.hpp"

#include <vn/error.hpp>

namespace vn::nn {
namespace {

void check_same(const std::vector<Parameter*>& target, const std::vector<Parameter*>& source) {
  bool same = target.size() == source.size();
  for (std::size_t i = 0; same && i < target.size(); ++i) {
    same = target[i]->value.rows() == source[i]->value.rows() && target[i]->value.cols() == source[i]->value.cols();
  }
  if (!same) throw Error("a target network must have the architecture of the network it follows");
}

}  // namespace

void polyak_update(const std::vector<Parameter*>& target, const std::vector<Parameter*>& source, float tau) {
  check_same(target, source);
  for (std::size_t i = 0; i < target.size(); ++i) {
    target[i]->value = tau * source[i]->value + (1 - tau) * target[i]->value;
  }
}

void copy_parameters(const std::vector<Parameter*>& target, const std::vector<Parameter*>& source) {
  check_same(target, source);
  for (std::size_t i = 0; i < target.size(); ++i) target[i]->value = source[i]->value;
}

}  // namespace vn::nn
