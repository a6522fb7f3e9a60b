// cogddn serve: the HTTP/JSON API and the browser studio (web/), on 127.0.0.1 by default.
#include <pthread.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "cli/agent_flags.h"
#include "cli/commands.h"
#include "core/runtime/agent_factory.h"
#include "web/server.h"

namespace cogddn::cli {

namespace {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string token;
  std::string kb;
  std::string runs;
  std::string data;
  std::string asset_db;
  bool primitives = false;
  int threads = 32;
  size_t max_runs = 16;
  double idle_timeout_s = 1800;
  int step_wait_ms = 10000;
  size_t payload_limit_mb = 16;
  int max_evals = 2;
};

void serve_command(const ServeOptions& o, const AgentFlags& flags) {
  web::ServerSpec spec;
  spec.host = o.host;
  spec.port = o.port;
  spec.token = o.token;
  if (spec.token.empty())
    if (const char* env = std::getenv("COGDDN_TOKEN")) spec.token = env;
  spec.kb_path = o.kb;
  spec.runs_dir = o.runs;
  spec.data_dir = o.data;
  spec.agent = agent_config_from_flags(flags);
  spec.factory.asset_db = o.asset_db;
  spec.factory.mesh_models = !o.primitives;
  spec.threads = o.threads;
  spec.runs.max_runs = o.max_runs;
  spec.runs.idle_timeout_s = o.idle_timeout_s;
  spec.step_wait_ms = o.step_wait_ms;
  spec.payload_limit_bytes = o.payload_limit_mb << 20;
  spec.max_evals = o.max_evals;

  // The matcher trains once per process; doing it now keeps the first run from waiting.
  if (spec.agent.agent == "cogddn" && !spec.agent.oracle_matcher) {
    std::fprintf(stderr, "cogddn serve: training the demand matcher...\n");
    if (auto m = core::shared_matcher(spec.agent.train_instructions); !m)
      throw CommandError{m.error().message()};
  }
  // SIGINT and SIGTERM go to one thread that stops the server, so the runs and
  // evaluations close in order (blocked here, before any server thread starts).
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  auto server = web::Server::create(spec);
  if (!server) throw CommandError{server.error().message()};
  web::Server& s = **server;
  std::thread stopper([&s, stop_signals] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    s.stop();
  });
  std::printf(
      "cogddn serve: studio and API at %s/ (API under /v1, OpenAPI at /v1/openapi.json)%s\n",
      s.url().c_str(), spec.token.empty() ? "" : "; /v1 needs the bearer token");
  std::fflush(stdout);
  const bool ok = s.serve();
  pthread_kill(stopper.native_handle(), SIGTERM);
  stopper.join();
  server->reset();
  if (!ok) throw CommandError{"the server stopped listening unexpectedly"};
}

}  // namespace

void add_serve_commands(CLI::App& app) {
  auto o = std::make_shared<ServeOptions>();
  CLI::App* serve = app.add_subcommand("serve", "Serve the HTTP/JSON API and the browser studio");
  serve->add_option("--host", o->host, "Address to listen on; anything but loopback needs a token");
  serve->add_option("--port", o->port, "Port (0: any free port, printed at start)")
      ->check(CLI::Range(0, 65535));
  serve->add_option("--token", o->token,
                    "Bearer token every /v1 request must send (default: $COGDDN_TOKEN)");
  serve->add_option("--kb", o->kb,
                    "Knowledge base (SQLite): served under /v1/kb, consulted and extended by runs");
  serve->add_option("--runs", o->runs,
                    "Folder for run directories and evaluations (default: runs stay in memory)");
  serve->add_option("--data", o->data,
                    "Folder of house and instruction files that clients may name");
  serve->add_option("--asset-db", o->asset_db, "ProcTHOR asset-database.json for ProcTHOR houses");
  serve->add_flag("--primitives", o->primitives,
                  "Draw objects as primitives (skip the furniture meshes)");
  serve->add_option("--threads", o->threads, "Handler threads (each serves one open connection)")
      ->check(CLI::Range(2, 1024));
  serve->add_option("--max-runs", o->max_runs, "Live runs at most (a new one then answers 503)")
      ->check(CLI::Range(1, 1024));
  serve
      ->add_option("--idle-timeout", o->idle_timeout_s,
                   "Seconds after which an unused run is closed")
      ->check(CLI::Range(1.0, 1e7));
  serve
      ->add_option("--step-wait-ms", o->step_wait_ms,
                   "How long a step request waits before answering 202")
      ->check(CLI::Range(0, 600000));
  serve->add_option("--payload-limit-mb", o->payload_limit_mb, "Largest request body, MiB")
      ->check(CLI::Range(1, 1024));
  serve->add_option("--max-evals", o->max_evals, "Evaluations running at once")
      ->check(CLI::Range(1, 64));
  auto flags = add_agent_flags(*serve);
  serve->callback([o, flags] { serve_command(*o, *flags); });
}

}  // namespace cogddn::cli
