// A headless OpenGL 3.3 core context on Mesa's OSMesa (llvmpipe): the default for the CLI,
// the HTTP server, evaluation workers and tests. The renderer draws into its own
// framebuffer object, so the context's own buffer is only a token 1x1 surface.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/render/gl_context.h"

namespace cogddn::sim {

struct OsMesaSpec {
  // llvmpipe with one rendering thread (LP_NUM_THREADS=1), for one of several evaluation
  // workers. llvmpipe reads the setting once, when the process creates its first OSMesa
  // context; later contexts inherit whatever the first one got.
  bool single_threaded = false;
};

class OsMesaContext final : public GlContext {
 public:
  // Errors when Mesa cannot give a 3.3 core context.
  static core::Result<std::shared_ptr<OsMesaContext>> create(const OsMesaSpec& spec = {});
  ~OsMesaContext() override;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  core::Status make_current() override;
  void release() override;
  GlProc get_proc_address(const char* name) const override;
  std::string renderer() const override { return renderer_; }

  // llvmpipe's thread count as the process's first context fixed it: the LP_NUM_THREADS
  // value then in force, or 0 when it was unset (llvmpipe then uses one thread per core).
  static int llvmpipe_threads();

 private:
  OsMesaContext() = default;
  struct State;
  std::unique_ptr<State> state_;
  std::string renderer_;
};

}  // namespace cogddn::sim
