// The one thing the renderer needs from an OpenGL 3.3 core context: to make it current on
// the calling thread and to resolve GL entry points for it. OSMesa (headless) and GLFW (a
// window) implement it; an EGL surfaceless context can be added behind the same interface.
#pragma once

#include <mutex>
#include <string>

#include "core/common/result.h"

namespace cogddn::sim {

// A GL entry point as the context hands it out; cast to the function's real type.
using GlProc = void (*)();

class GlContext;

// The context this thread last made current through GlContext::make_current. OSMesa and
// libGL's driver share Mesa's one current-context slot, so neither toolkit's own record
// says for sure which of them is current; contexts consult this as well.
inline const GlContext*& context_current_on_this_thread() {
  thread_local const GlContext* current = nullptr;
  return current;
}

// Held around every use of a GL context in this process: creation, teardown, uploads and
// the GL half of every frame. Mesa 22's OSMesa contexts share one llvmpipe screen and its
// LLVM JIT, which is not safe to run on two threads at once: in `cogddn eval --jobs 2` a
// frame drawn on one worker while another compiled a new house's shaders crashed inside
// Mesa in about one run in eight. Culling, read-back conversion, perception, planning and
// reasoning stay outside it and run in parallel.
inline std::mutex& gl_mutex() {
  static std::mutex m;
  return m;
}

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on this thread (cheap when it already is).
  virtual core::Status make_current() = 0;
  // The entry point `name` ("glDrawElements") for this context; nullptr when absent. Only
  // valid while the context is current.
  virtual GlProc get_proc_address(const char* name) const = 0;
  // "llvmpipe (LLVM 15.0.6, 256 bits)", for logs and bench output.
  virtual std::string renderer() const = 0;
  // Makes no context current on this thread if this one is. Mesa keeps each thread's current
  // context by pointer, so a context destroyed on one thread while another still has it
  // current crashes that thread's next MakeCurrent: headless contexts are released after
  // every use. A no-op where one thread owns the context for good (the studio's window).
  virtual void release() {}
};

}  // namespace cogddn::sim
