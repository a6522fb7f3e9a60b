#include "sim/render/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <mutex>

namespace cogddn::sim {

namespace {

std::mutex first_context_mutex;
bool first_context_made = false;
int first_context_threads = 0;

// Called before every context creation; only the first call can still change llvmpipe.
void fix_llvmpipe_threads(bool single_threaded) {
  std::lock_guard lock(first_context_mutex);
  if (first_context_made) return;
  if (single_threaded) setenv("LP_NUM_THREADS", "1", 1);
  const char* env = std::getenv("LP_NUM_THREADS");
  first_context_threads = env ? std::atoi(env) : 0;
  first_context_made = true;
}

}  // namespace

struct OsMesaContext::State {
  OSMesaContext context = nullptr;
  // OSMesaMakeCurrent needs a colour buffer even though nothing is drawn into it.
  std::vector<unsigned char> token_buffer = std::vector<unsigned char>(4, 0);
};

core::Result<std::shared_ptr<OsMesaContext>> OsMesaContext::create(const OsMesaSpec& spec) {
  fix_llvmpipe_threads(spec.single_threaded);
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  std::shared_ptr<OsMesaContext> out(new OsMesaContext());
  out->state_ = std::make_unique<State>();
  std::lock_guard gl(gl_mutex());
  out->state_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!out->state_->context)
    return core::Error{"OSMesa", "cannot create an OpenGL 3.3 core context"};
  if (auto current = out->make_current(); !current) return current.error();
  using GetStringFn = const unsigned char* (*)(unsigned int);
  auto get_string = reinterpret_cast<GetStringFn>(out->get_proc_address("glGetString"));
  constexpr unsigned int kGlRenderer = 0x1F01;
  const unsigned char* name = get_string ? get_string(kGlRenderer) : nullptr;
  out->renderer_ = name ? reinterpret_cast<const char*>(name) : "unknown";
  // Current only while in use, like every renderer call (GlContext::release says why).
  out->release();
  return out;
}

OsMesaContext::~OsMesaContext() {
  if (context_current_on_this_thread() == this) context_current_on_this_thread() = nullptr;
  std::lock_guard gl(gl_mutex());
  if (state_ && state_->context) OSMesaDestroyContext(state_->context);
}

core::Status OsMesaContext::make_current() {
  const GlContext*& current = context_current_on_this_thread();
  if (current == this && OSMesaGetCurrentContext() == state_->context) return core::Ok{};
  if (!OSMesaMakeCurrent(state_->context, state_->token_buffer.data(), GL_UNSIGNED_BYTE, 1, 1))
    return core::Error{"OSMesa", "cannot make the context current"};
  current = this;
  return core::Ok{};
}

void OsMesaContext::release() {
  if (!state_ || OSMesaGetCurrentContext() != state_->context) return;
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  if (context_current_on_this_thread() == this) context_current_on_this_thread() = nullptr;
}

GlProc OsMesaContext::get_proc_address(const char* name) const {
  return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
}

int OsMesaContext::llvmpipe_threads() {
  std::lock_guard lock(first_context_mutex);
  return first_context_threads;
}

}  // namespace cogddn::sim
