// The data every layer works on: float matrices with one column per sample, read and
// written through Eigen maps, and the grow-only storage behind a layer's outputs.
#pragma once

#include <Eigen/Core>
#include <new>

namespace vn::nn {

using Matrix = Eigen::MatrixXf;
using View = Eigen::Map<const Matrix>;  // contiguous, column-major, read-only
using MutableView = Eigen::Map<Matrix>;

inline View view(const Matrix& m) { return View(m.data(), m.rows(), m.cols()); }
inline MutableView mutable_view(Matrix& m) { return MutableView(m.data(), m.rows(), m.cols()); }

// Points `v` at other data. Assigning to a Map copies coefficients; rebinding it takes
// placement new, as Eigen's documentation shows ("Changing the mapped array").
inline void rebind(View& v, const View& to) { new (&v) View(to.data(), to.rows(), to.cols()); }

// Per-sample shape of an activation: an image is height × width × channels, stored
// row-major with the channels of a pixel together (HWC, as the batch's images); a plain
// vector is {size, 1, 1}. A column of a batch matrix holds one sample in this order.
struct Shape {
  int channels = 0;
  int height = 1;
  int width = 1;

  int size() const { return channels * height * width; }
  friend bool operator==(const Shape&, const Shape&) = default;
};

// Storage for one activation that grows to the largest batch it has held and never
// shrinks, so a network used with batches of 1 (policy) and of 256 (learn) allocates
// only the first time it sees each size.
class Buffer {
 public:
  MutableView resize(Eigen::Index rows, Eigen::Index cols) {
    if (rows * cols > storage_.size()) storage_.resize(rows * cols);
    rows_ = rows;
    cols_ = cols;
    return map();
  }
  MutableView map() { return MutableView(storage_.data(), rows_, cols_); }
  View view() const { return View(storage_.data(), rows_, cols_); }

 private:
  Eigen::VectorXf storage_;
  Eigen::Index rows_ = 0;
  Eigen::Index cols_ = 0;
};

}  // namespace vn::nn
