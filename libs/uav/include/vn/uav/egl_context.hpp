// vn::uav::EglContext: an OpenGL ES 3 context with no window and no X server, for rendering
// into framebuffer objects.
//
// It picks the platform by itself: a GPU through the EGL device platform when there is one
// (an NVIDIA driver, or a Mesa hardware driver), otherwise Mesa's llvmpipe through the
// surfaceless platform. description() says which was chosen, for the run's log.
#pragma once

#include <string>

namespace vn::uav {

class EglContext {
 public:
  EglContext();  // throws vn::Error when no headless OpenGL ES 3 is available
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes this the current context of the calling thread (cheap when it already is);
  // throws vn::Error when it is current in another thread.
  void make_current();
  // The same without throwing, for destructors: false where it cannot be made current.
  bool try_make_current() noexcept;

  const std::string& description() const { return description_; }

 private:
  bool open(void* display, const std::string& platform);

  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string description_;
};

}  // namespace vn::uav
