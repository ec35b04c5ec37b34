#include "vn/nn/parallel.hpp"

namespace vn::nn {
namespace {

int& configured() {
  static int count = omp_get_max_threads();
  return count;
}

}  // namespace

void set_threads(int threads) { configured() = threads > 0 ? threads : omp_get_max_threads(); }

int threads() { return configured(); }

}  // namespace vn::nn
