// The HTTP server of `cogddn serve`: cpp-httplib configured for this use (TCP_NODELAY, a
// sized thread pool, a payload limit, keep-alive, error and exception handlers that answer
// in the API's JSON shape, a bearer token on every /v1 request when set) in front of the
// routes of routes_*.cpp.
#pragma once

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"
#include "web/router.h"
#include "web/server_spec.h"

namespace httplib {
class Server;
}

namespace cogddn::web {

struct ServerContext;

class Server {
 public:
  // Opens the knowledge base, prepares the run factory and binds the port. Errors: a
  // non-loopback host without a token, a port in use, an unreadable knowledge base.
  static core::Result<std::unique_ptr<Server>> create(ServerSpec spec);
  ~Server();  // stops serving, closes every run and evaluation
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // The bound port (the free one chosen when spec.port was 0).
  int port() const { return port_; }
  std::string url() const;
  // Serves until stop(); returns false when listening failed.
  bool serve();
  // Serves on a thread of its own (tests, benchmarks).
  void start();
  void stop();
  // Every route, for the OpenAPI check.
  std::vector<RouteInfo> routes() const { return router_.routes(); }

 private:
  Server() = default;
  // Sets up http_: transport settings, the pre-routing handler, the routes, the error handlers.
  void configure();
  // TCP_NODELAY, the handler thread pool, the payload limit, keep-alive and timeouts.
  void configure_transport();
  // One handler for every method and path: the bearer-token check, then router_.
  void add_route_handlers();

  std::unique_ptr<ServerContext> ctx_;
  std::unique_ptr<httplib::Server> http_;
  Router router_;
  int port_ = 0;
  int listen_socket_ = -1;  // as cpp-httplib created it, to widen its backlog after bind
  std::thread thread_;
};

}  // namespace cogddn::web
