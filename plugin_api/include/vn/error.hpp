// vn::Error: the one exception type of VizNav. Its message is a full sentence a user
// can act on (what, where, what to do); the host prints it as one line and exits.
#pragma once

#include <stdexcept>
#include <string>

namespace vn {

// Default visibility: plugins are built with hidden symbols, and the host must still
// recognise an Error thrown inside a plugin.
class __attribute__((visibility("default"))) Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vn
