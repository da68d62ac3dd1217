#include "render/gl_context.hpp"

#include <GL/osmesa.h>

#include <cstdlib>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace oac::render {

namespace {
// MuJoCo draws into its own framebuffer object; the default framebuffer only
// has to exist for OSMesaMakeCurrent.
constexpr int kDefaultBufferSide = 4;

// MuJoCo (3.0 and later) loads its OpenGL functions itself, once per process,
// in the first mjr_makeContext. Unless MUJOCO_GL names the platform it takes
// the first of eglGetProcAddress, OSMesaGetProcAddress and glXGetProcAddressARB
// that the process's global symbols hold: a process that also has libEGL
// loaded (a GUI toolkit, a Python module, a preload) would get EGL's entry
// points, which do nothing in an OSMesa context (MuJoCo stops with "gladLoadGL
// error"). Our contexts are always OSMesa, so MuJoCo is told so, whatever the
// environment said; this runs before any context exists, so before MuJoCo reads it.
void tell_mujoco_the_gl_platform() {
  static std::once_flag once;
  std::call_once(once, [] { setenv("MUJOCO_GL", "osmesa", 1); });
}
}  // namespace

OffscreenContext::OffscreenContext()
    : buffer_(static_cast<std::size_t>(kDefaultBufferSide) * kDefaultBufferSide * 4) {
  tell_mujoco_the_gl_platform();
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!context_) throw std::runtime_error("OSMesaCreateContextExt failed: no off-screen OpenGL context");
}

OffscreenContext::~OffscreenContext() {
  if (is_current()) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(context_);
}

void OffscreenContext::make_current() {
  const auto me = std::this_thread::get_id();
  if (owner_ != std::thread::id() && owner_ != me) {
    std::ostringstream msg;
    msg << "OffscreenContext: made current by thread " << owner_ << ", now used from thread " << me
        << "; create one context per thread (thread_offscreen_context())";
    throw std::logic_error(msg.str());
  }
  if (is_current()) return;
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kDefaultBufferSide, kDefaultBufferSide))
    throw std::runtime_error("OSMesaMakeCurrent failed");
  owner_ = me;
  // Rows of odd-width RGB images are not 4-byte aligned; read them packed.
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

bool OffscreenContext::is_current() const { return OSMesaGetCurrentContext() == context_; }

std::shared_ptr<OffscreenContext> thread_offscreen_context() {
  thread_local std::shared_ptr<OffscreenContext> context;
  if (!context) context = std::make_shared<OffscreenContext>();
  return context;
}

}  // namespace oac::render
