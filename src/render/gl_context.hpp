#pragma once
// An OSMesa off-screen OpenGL context. OpenGL binds a context to one thread at
// a time, and MuJoCo's mjrContext keeps GL object names that only mean
// something inside the context that created them. So: one context per thread,
// made current only by the thread that first made it current, and every
// renderer created in a thread keeps that thread's context alive.
#include <memory>
#include <thread>
#include <vector>

struct osmesa_context;  // from GL/osmesa.h, kept out of this header

namespace oac::render {

class OffscreenContext {
 public:
  // Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer (what
  // MuJoCo's shadows and reflections need). Rendering goes to MuJoCo's own
  // off-screen framebuffer object, so the OSMesa buffer bound here is tiny.
  // The first context sets MUJOCO_GL=osmesa for the process, so that MuJoCo
  // takes its OpenGL functions from OSMesa even when libEGL or libGLX is
  // loaded too (MuJoCo reads it once, in the first mjr_makeContext).
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes the context current in the calling thread. The first call fixes the
  // owner thread; a call from any other thread throws std::logic_error, since
  // sharing a GL context between threads is undefined behaviour.
  void make_current();
  bool is_current() const;
  // The thread that made the context current; std::thread::id() before that.
  std::thread::id owner_thread() const { return owner_; }

 private:
  osmesa_context* context_ = nullptr;
  std::vector<unsigned char> buffer_;
  std::thread::id owner_;
};

// The calling thread's context, created on first use. The thread holds one
// reference until it exits, each renderer another, so the context outlives
// both. A trial worker thread gets its own context by calling this.
std::shared_ptr<OffscreenContext> thread_offscreen_context();

}  // namespace oac::render
