// Fuzz target: HTTP requests as the API's handlers receive them, in-process (the router of
// `cogddn serve` over a real knowledge base, runs folder and data folder; no socket). An
// input is up to four requests separated by a line "=====", each written as
//   METHOD /path?query
//   Header: value
//   (blank line)
//   body
// "$RUN" and "$KB" in a path or body stand for the run and knowledge-base entry the input
// created last, so one input can create a run and then step it. Runs an input created are
// deleted after it. Findings: crashes, sanitizer reports, exceptions escaping a handler,
// a 500 answer, and an error answer outside the API's {"error":{code,type,message}} shape.
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/house/house_ref.h"
#include "sim/house/procthor_io.h"
#include "web/router.h"
#include "web/server_context.h"

namespace {

using cogddn::core::Json;
namespace web = cogddn::web;

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "http_handlers_fuzz: %s\n", what.c_str());
  std::abort();
}

// The server's pieces as Server::create puts them together, minus the listening socket.
struct Harness {
  std::string root;
  web::ServerContext ctx;
  web::Router router;

  Harness() {
    std::string templ =
        (std::filesystem::temp_directory_path() / "cogddn-http-fuzz-XXXXXX").string();
    if (!mkdtemp(templ.data())) finding("mkdtemp failed");
    root = templ;
    std::filesystem::create_directories(root + "/data");
    std::filesystem::create_directories(root + "/runs");
    auto house = cogddn::sim::load_house_ref("gen:4", cogddn::sim::AssetResolver());
    if (!house || !cogddn::sim::save_house(*house, root + "/data/house.json"))
      finding("cannot write the data folder's house");

    web::ServerSpec& spec = ctx.spec;
    spec.kb_path = root + "/kb.sqlite";
    spec.runs_dir = root + "/runs";
    spec.data_dir = root + "/data";
    spec.factory.mesh_models = false;
    spec.runs.max_runs = 4;
    spec.step_wait_ms = 2000;
    spec.max_evals = 1;
    spec.max_eval_jobs = 1;
    ctx.paths = web::ClientPaths(spec.data_dir);
    auto kb = cogddn::core::KbStore::open(spec.kb_path);
    if (!kb) finding("kb: " + kb.error().message());
    ctx.kb = std::move(kb).value();
    auto retriever = cogddn::core::KbRetriever::open(*ctx.kb);
    if (!retriever) finding("retriever: " + retriever.error().message());
    ctx.retriever = std::move(retriever).value();
    ctx.evals_dir = spec.runs_dir + "/evals";
    auto factory = cogddn::sim::RunFactory::create(spec.factory);
    if (!factory) finding("factory: " + factory.error().message());
    ctx.factory = std::move(factory).value();
    ctx.runs = std::make_unique<web::RunRegistry>(spec.runs);
    ctx.evals = std::make_unique<web::EvalRegistry>(spec.max_evals);
    web::add_meta_routes(router, ctx);
    web::add_run_routes(router, ctx);
    web::add_kb_routes(router, ctx);
    web::add_eval_routes(router, ctx);
  }
  ~Harness() {
    ctx.evals.reset();
    ctx.runs.reset();
    std::error_code ec;
    std::filesystem::remove_all(root, ec);
  }
};

// Lives across inputs, as a server does, until the replay's teardown.
Harness* the_harness = nullptr;

Harness& harness() {
  if (!the_harness) the_harness = new Harness();
  return *the_harness;
}

std::string percent_decoded(std::string_view s, bool plus_is_space) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    auto hex = [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; };
    if (s[i] == '%' && i + 2 < s.size() && hex(s[i + 1]) && hex(s[i + 2])) {
      out += char(std::stoi(std::string(s.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      out += plus_is_space && s[i] == '+' ? ' ' : s[i];
    }
  }
  return out;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  if (to.empty()) return;
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

httplib::Request request_from(std::string_view text, const std::string& run,
                              const std::string& kb) {
  httplib::Request req;
  const size_t eol = text.find('\n');
  std::string line(text.substr(0, eol));
  std::string_view rest = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
  const size_t space = line.find(' ');
  req.method = line.substr(0, space);
  std::string target = space == std::string::npos ? "/" : line.substr(space + 1);
  replace_all(target, "$RUN", run);
  replace_all(target, "$KB", kb);
  const size_t q = target.find('?');
  req.path = percent_decoded(target.substr(0, q), false);
  if (q != std::string::npos) {
    const std::string query = target.substr(q + 1);
    size_t start = 0;
    while (start <= query.size()) {
      const size_t amp = std::min(query.find('&', start), query.size());
      const std::string pair = query.substr(start, amp - start);
      const size_t eq = pair.find('=');
      if (!pair.empty())
        req.params.emplace(
            percent_decoded(pair.substr(0, eq), true),
            eq == std::string::npos ? "" : percent_decoded(pair.substr(eq + 1), true));
      start = amp + 1;
    }
  }
  while (!rest.empty()) {
    const size_t end = rest.find('\n');
    const std::string_view header = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    if (header.empty()) break;
    const size_t colon = header.find(':');
    if (colon == std::string_view::npos) continue;
    std::string value(header.substr(colon + 1));
    value.erase(0, value.find_first_not_of(' '));
    req.headers.emplace(std::string(header.substr(0, colon)), value);
  }
  req.body = std::string(rest);
  replace_all(req.body, "$RUN", run);
  replace_all(req.body, "$KB", kb);
  return req;
}

void check_answer(const httplib::Request& req, const httplib::Response& res) {
  const std::string what = req.method + " " + req.path;
  if (res.status < 100 || res.status > 599)
    finding(what + ": status " + std::to_string(res.status));
  if (res.status >= 500 && res.status != 503)
    finding(what + ": answered " + std::to_string(res.status) + ": " + res.body);
  if (res.status < 400) return;
  const Json j = Json::parse(res.body, nullptr, false);
  if (!j.is_object() || !j.contains("error") || !j["error"].is_object())
    finding(what + ": error body " + res.body);
  const Json& e = j["error"];
  if (e.value("code", 0) != res.status || !e.contains("type") || !e["type"].is_string() ||
      !e.contains("message") || !e["message"].is_string() ||
      e["message"].get<std::string>().empty())
    finding(what + ": error shape " + res.body);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 20)) return 0;
  Harness& h = harness();
  std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string run, kb;
  std::vector<std::string> created_runs;
  for (int n = 0; n < 4 && !input.empty(); ++n) {
    const size_t sep = input.find("\n=====\n");
    const std::string_view one = input.substr(0, sep);
    input = sep == std::string_view::npos ? std::string_view() : input.substr(sep + 7);
    const httplib::Request req = request_from(one, run, kb);
    httplib::Response res;
    try {
      web::write_answer(h.router.dispatch(req), res);
    } catch (const std::exception& e) {
      finding(req.method + " " + req.path + ": exception " + e.what());
    }
    check_answer(req, res);
    if (res.status == 201) {
      const Json j = Json::parse(res.body, nullptr, false);
      if (j.is_object() && j.contains("id")) {
        if (req.path == "/v1/runs" && j["id"].is_string()) created_runs.push_back(run = j["id"]);
        if (req.path == "/v1/kb/entries" && j["id"].is_number_integer())
          kb = std::to_string(j["id"].get<int64_t>());
      }
    }
  }
  for (const std::string& id : created_runs) {
    httplib::Request del;
    del.method = "DELETE";
    del.path = "/v1/runs/" + id;
    (void)h.router.dispatch(del);
  }
  // Evaluations stop with the input that started them: one left running would still be
  // drawing when the process exits and its statics (LLVM's among them) are destroyed.
  for (const auto& entry : h.ctx.evals->list()) {
    entry->evaluation->cancel();
    entry->evaluation->wait();
  }
  return 0;
}

// Closes the runs the janitor has not yet disposed of and joins its thread: left running,
// it could still be tearing down a renderer while exit() destroys Mesa's statics.
extern "C" void fuzz_target_teardown() {
  delete the_harness;
  the_harness = nullptr;
}
