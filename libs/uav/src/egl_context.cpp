#include <vn/uav/egl_context.hpp>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <cstdlib>
#include <sstream>
#include <vector>
#include <vn/error.hpp>

namespace vn::uav {
namespace {

bool has_extension(const char* list, const std::string& name) {
  if (!list) return false;
  std::istringstream words(list);
  for (std::string word; words >> word;)
    if (word == name) return true;
  return false;
}

template <class Function>
Function egl_function(const char* name) {
  return reinterpret_cast<Function>(eglGetProcAddress(name));
}

}  // namespace

EglContext::EglContext() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const auto get_display = egl_function<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!has_extension(client, "EGL_EXT_platform_base") || !get_display) {
    throw vn::Error(
        "the camera needs EGL with platform extensions (EGL_EXT_platform_base); install libegl1 and "
        "Mesa's libegl-mesa0, or an NVIDIA driver");
  }

  // A GPU first: every EGL device but Mesa's software one.
  if (has_extension(client, "EGL_EXT_platform_device") && has_extension(client, "EGL_EXT_device_enumeration")) {
    const auto query_devices = egl_function<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    const auto device_string = egl_function<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    EGLint count = 0;
    if (query_devices && device_string && query_devices(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
      query_devices(count, devices.data(), &count);
      for (EGLDeviceEXT device : devices) {
        if (has_extension(device_string(device, EGL_EXTENSIONS), "EGL_MESA_device_software")) continue;
        if (open(get_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr), "EGL device platform (GPU)")) return;
      }
    }
  }
  // llvmpipe: the camera's frames are small, and handing each to render threads costs more
  // than it saves, while the learner wants the cores for its GEMMs. Render in the calling
  // thread unless the user asked otherwise.
  setenv("LP_NUM_THREADS", "0", 0);
  if (has_extension(client, "EGL_MESA_platform_surfaceless") &&
      open(get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
           std::string("EGL surfaceless platform (no GPU found; LP_NUM_THREADS=") + std::getenv("LP_NUM_THREADS") +
               ")")) {
    return;
  }
  throw vn::Error(
      "the camera found no headless OpenGL ES 3: neither a GPU through the EGL device platform nor "
      "Mesa's surfaceless platform; install libegl-mesa0 and libgl1-mesa-dri (llvmpipe), or an NVIDIA "
      "driver with EGL");
}

bool EglContext::open(void* display, const std::string& platform) {
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) return false;
  if (!has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context") ||
      !eglBindAPI(EGL_OPENGL_ES_API)) {
    return false;
  }
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &configs) || configs < 1) return false;
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) return false;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    return false;
  }
  display_ = display;
  context_ = context;
  description_ = platform + ", " + reinterpret_cast<const char*>(glGetString(GL_RENDERER)) + ", " +
                 reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return true;
}

EglContext::~EglContext() {
  if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  // No eglTerminate: EGL hands every caller the same display, so terminating it would pull
  // it from under any other camera in the process (another env, another plugin).
}

bool EglContext::try_make_current() noexcept {
  return eglGetCurrentContext() == context_ || eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
}

void EglContext::make_current() {
  // A context is current in one thread at a time, and it stays current in the thread that
  // made it: an env stepped from another thread would render nothing, so say so.
  if (!try_make_current()) {
    throw vn::Error(eglGetError() == EGL_BAD_ACCESS
                        ? "the camera's OpenGL context is current in another thread: step an env in the thread "
                          "that made it (viznav.VectorEnv makes each env in the thread that steps it)"
                        : "the camera's OpenGL context could not be made current (eglMakeCurrent failed)");
  }
}

}  // namespace vn::uav
