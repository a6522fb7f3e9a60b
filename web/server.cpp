#include "web/server.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <sys/socket.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "web/server_context.h"

namespace cogddn::web {

bool is_loopback_host(const std::string& host) {
  // Only a literal 127.0.0.0/8 address: a name such as "127.example.org" resolves anywhere.
  in_addr a{};
  return host == "localhost" || host == "::1" ||
         (inet_pton(AF_INET, host.c_str(), &a) == 1 && (ntohl(a.s_addr) >> 24) == 127);
}

namespace {

// Compares in time independent of where the strings differ.
bool same_secret(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (size_t i = 0; i < a.size(); ++i) diff |= uint8_t(a[i]) ^ uint8_t(i < b.size() ? b[i] : 0);
  return diff == 0;
}

// Messages for the errors cpp-httplib produces before a route runs.
std::string transport_message(int status, size_t payload_limit) {
  switch (status) {
    case 400:
      return "the request could not be parsed as HTTP";
    case 413:
      return "the request body is larger than the server's limit of " +
             std::to_string(payload_limit) + " bytes";
    case 414:
      return "the request URI is too long";
    case 416:
      return "the requested range cannot be satisfied";
    default:
      return "the request failed (" + std::to_string(status) + ")";
  }
}

// True when the request declares a body larger than `limit` bytes (or a Content-Length
// that is no number at all), so it can be refused from its headers alone.
bool declares_too_large_body(const httplib::Request& req, size_t limit) {
  if (!req.has_header("Content-Length")) return false;
  const std::string declared = req.get_header_value("Content-Length");
  if (declared.empty() || declared.find_first_not_of("0123456789") != std::string::npos)
    return true;
  errno = 0;
  const unsigned long long n = std::strtoull(declared.c_str(), nullptr, 10);
  return errno == ERANGE || n > limit;
}

// Before routing: gives a body-less request an empty body, relabels form bodies as JSON and
// refuses a declared body over `body_limit` from its headers.
void add_pre_routing_handler(httplib::Server& h, size_t body_limit) {
  // RFC 9112: a request with neither Content-Length nor Transfer-Encoding has no body.
  // cpp-httplib 0.11 instead reads a POST/PATCH/DELETE body until the connection closes, so
  // `curl -X POST .../reset` stalled for the read timeout and then got a 400. The request
  // object handed here is the library's own mutable one (declared const only in the
  // handler's signature); saying "no body" before the body is read fixes that.
  // A declared size over the limit is refused here, from the headers: cpp-httplib would
  // first read and discard the whole declared body, holding this handler thread for up to
  // the 30 s read timeout per request (a few such clients stall every handler). The body is
  // left unread, so the connection must not be reused: "Connection: close".
  // `curl -d` (the docs' examples) labels a JSON body application/x-www-form-urlencoded;
  // Debian's compiled cpp-httplib refuses such bodies over 8 KiB with a 413 (its own form
  // limit). The routes read JSON whatever the label says, so the label is corrected first.
  h.set_pre_routing_handler([body_limit](const httplib::Request& req, httplib::Response& res) {
    httplib::Headers& headers = const_cast<httplib::Request&>(req).headers;
    if (!req.has_header("Content-Length") && !req.has_header("Transfer-Encoding"))
      headers.emplace("Content-Length", "0");
    if (req.get_header_value("Content-Type").rfind("application/x-www-form-urlencoded", 0) == 0) {
      headers.erase("Content-Type");
      headers.emplace("Content-Type", "application/json");
    }
    if (!declares_too_large_body(req, body_limit))
      return httplib::Server::HandlerResponse::Unhandled;
    headers.erase("Connection");
    headers.emplace("Connection", "close");
    write_answer(ApiError{413, api_error_type(413), transport_message(413, body_limit),
                          core::Json::object()},
                 res);
    return httplib::Server::HandlerResponse::Handled;
  });
}

// Rewrites cpp-httplib's own errors and uncaught exceptions into the API's JSON shape.
void add_error_handlers(httplib::Server& h, size_t limit) {
  // cpp-httplib calls this for every status >= 400, also for answers a route wrote: only
  // its own (body-less or plain-text) errors are rewritten into the JSON shape.
  h.set_error_handler(httplib::Server::HandlerWithResponse(
      [limit](const httplib::Request&, httplib::Response& res) {
        if (res.get_header_value("Content-Type") == "application/json")
          return httplib::Server::HandlerResponse::Unhandled;
        write_answer(ApiError{res.status, api_error_type(res.status),
                              transport_message(res.status, limit), core::Json::object()},
                     res);
        return httplib::Server::HandlerResponse::Handled;
      }));
  h.set_exception_handler(
      [](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "unknown exception";
        try {
          if (ep) std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        std::fprintf(stderr, "cogddn serve: %s %s: %s\n", req.method.c_str(), req.path.c_str(),
                     what.c_str());
        write_answer(internal_error("internal error while answering " + req.method + " " +
                                    req.path + ": " + what),
                     res);
      });
}

}  // namespace

core::Result<std::unique_ptr<Server>> Server::create(ServerSpec spec) {
  if (!is_loopback_host(spec.host) && spec.token.empty())
    return core::Error{"--host " + spec.host,
                       "serving beyond this machine needs a token (--token or the COGDDN_TOKEN "
                       "environment variable)"};
  if (spec.port < 0 || spec.port > 65535) return core::Error{"--port", "must be in 0..65535"};
  if (spec.threads < 2 || spec.threads > 1024)
    return core::Error{"--threads", "must be in 2..1024"};
  if (spec.runs.max_runs < 1) return core::Error{"--max-runs", "must be at least 1"};

  std::unique_ptr<Server> s(new Server());
  auto ctx = std::make_unique<ServerContext>();
  ctx->paths = ClientPaths(spec.data_dir);
  if (!spec.data_dir.empty() && !std::filesystem::is_directory(spec.data_dir))
    return core::Error{"--data " + spec.data_dir, "is not a folder"};
  if (!spec.kb_path.empty()) {
    auto kb = core::KbStore::open(spec.kb_path);
    if (!kb) return kb.error().as_error();
    ctx->kb = std::move(kb).value();
    auto retriever = core::KbRetriever::open(*ctx->kb);
    if (!retriever) return retriever.error().as_error();
    ctx->retriever = std::move(retriever).value();
  }
  if (!spec.runs_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(spec.runs_dir, ec);
    if (ec)
      return core::Error{"--runs " + spec.runs_dir, "cannot create the folder: " + ec.message()};
    spec.runs_dir = std::filesystem::absolute(spec.runs_dir).string();
    ctx->evals_dir = spec.runs_dir + "/evals";
  }
  auto factory = sim::RunFactory::create(spec.factory);
  if (!factory) return factory.error();
  ctx->factory = std::move(factory).value();
  ctx->runs = std::make_unique<RunRegistry>(spec.runs);
  ctx->evals = std::make_unique<EvalRegistry>(spec.max_evals);
  ctx->spec = std::move(spec);
  s->ctx_ = std::move(ctx);

  add_meta_routes(s->router_, *s->ctx_);
  add_run_routes(s->router_, *s->ctx_);
  add_kb_routes(s->router_, *s->ctx_);
  add_eval_routes(s->router_, *s->ctx_);
  s->configure();

  const ServerSpec& sp = s->ctx_->spec;
  if (sp.port == 0) {
    s->port_ = s->http_->bind_to_any_port(sp.host);
    if (s->port_ <= 0) return core::Error{"--host " + sp.host, "cannot bind to any port"};
  } else {
    if (!s->http_->bind_to_port(sp.host, sp.port))
      return core::Error{sp.host + ":" + std::to_string(sp.port),
                         "cannot bind (in use, or not an address of this machine)"};
    s->port_ = sp.port;
  }
  // Debian's compiled cpp-httplib listens with a backlog of 5: a burst of clients (50 runs
  // created at once in bench/load_bench) overflowed it and connections were reset before
  // they were accepted. Calling listen() again on a listening socket resizes its backlog.
  if (s->listen_socket_ >= 0) ::listen(s->listen_socket_, SOMAXCONN);
  return s;
}

void Server::configure() {
  http_ = std::make_unique<httplib::Server>();
  httplib::Server& h = *http_;
  const ServerSpec& sp = ctx_->spec;
  configure_transport();
  add_pre_routing_handler(h, sp.payload_limit_bytes);
  add_route_handlers();
  add_error_handlers(h, sp.payload_limit_bytes);
}

void Server::configure_transport() {
  httplib::Server& h = *http_;
  const ServerSpec& sp = ctx_->spec;
  // Without TCP_NODELAY a keep-alive client waits ~40 ms for each response (Nagle + delayed ACK).
  h.set_tcp_nodelay(true);
  h.set_socket_options([this](socket_t sock) {
    httplib::default_socket_options(sock);
    listen_socket_ = int(sock);
  });
  // One handler thread serves one connection for its whole keep-alive life.
  const size_t threads = size_t(sp.threads);
  h.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  h.set_payload_max_length(sp.payload_limit_bytes);
  h.set_keep_alive_max_count(size_t(sp.keep_alive_max_requests));
  h.set_keep_alive_timeout(sp.keep_alive_timeout_s);
  h.set_read_timeout(30, 0);
  h.set_write_timeout(30, 0);
}

void Server::add_route_handlers() {
  httplib::Server& h = *http_;
  // The token is checked once the request has been read whole: answering 401 from a
  // pre-routing handler leaves an unread body on a keep-alive connection, and the client's
  // next request on it would then be parsed from the middle of that body.
  const std::string token = ctx_->spec.token;
  auto route = [this, token](const httplib::Request& req, httplib::Response& res) {
    // The studio's own files hold no data; everything under /v1 needs the token.
    if (!token.empty() && req.path.rfind("/v1", 0) == 0) {
      const std::string auth = req.get_header_value("Authorization");
      const std::string prefix = "Bearer ";
      if (auth.rfind(prefix, 0) != 0 || !same_secret(auth.substr(prefix.size()), token)) {
        write_answer(
            unauthorized(auth.empty() ? "this server needs \"Authorization: Bearer <token>\""
                                      : "the bearer token is not this server's"),
            res);
        res.set_header("WWW-Authenticate", "Bearer");
        return;
      }
    }
    write_answer(router_.dispatch(req), res);
  };
  h.Get(".*", route);
  h.Post(".*", route);
  h.Put(".*", route);
  h.Patch(".*", route);
  h.Delete(".*", route);
  h.Options(".*", route);
}

std::string Server::url() const {
  const std::string& host = ctx_->spec.host;
  return "http://" + (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" +
         std::to_string(port_);
}

bool Server::serve() {
  return http_->listen_after_bind();
}

void Server::start() {
  auto over = std::make_shared<std::atomic<bool>>(false);
  thread_ = std::thread([this, over] {
    serve();
    *over = true;
  });
  // listen_after_bind sets is_running before it accepts; wait so stop() cannot race it.
  while (!http_->is_running() && !*over) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void Server::stop() {
  if (http_) http_->stop();
  if (thread_.joinable()) thread_.join();
}

Server::~Server() {
  stop();
  ctx_.reset();
}

}  // namespace cogddn::web
