// /v1/kb: the knowledge base (core::KbStore) with ETags. An entry's ETag is its revision;
// PATCH and DELETE need If-Match, so two editors can never silently overwrite each other.
#include "core/kb/entry_json.h"
#include "core/kb/situation.h"
#include "web/request_io.h"
#include "web/server_context.h"

namespace cogddn::web {

namespace {

ApiResult<core::KbStore*> store_of(ServerContext& ctx) {
  if (!ctx.kb) {
    ApiError e = unavailable("the server has no knowledge base (start it with --kb FILE)");
    e.type = "no_kb";
    return e;
  }
  return ctx.kb.get();
}

Reply entry_reply(const core::KbEntry& e, int status = 200) {
  return Reply::json(core::kb_entry_to_json(e), status)
      .with_header("ETag", revision_etag(e.revision));
}

// A failed If-Match is 412 Precondition Failed, with the revision the entry is at now.
ApiError stale(const core::KbError& error) {
  if (error.kind != core::KbErrorKind::Conflict) return from_kb_error(error);
  ApiError e = precondition_failed(error.message() + "; read it again and re-apply the change");
  e.details["current_revision"] = error.current_revision;
  return e;
}

// Names what an If-Match asked for ("revision 3", "revisions 1, 2").
std::string asked_revisions(const IfMatch& m) {
  std::string out = m.revisions.size() == 1 ? "revision " : "revisions ";
  for (size_t i = 0; i < m.revisions.size(); ++i)
    out += (i ? ", " : "") + std::to_string(m.revisions[i]);
  return out;
}

Answer list_entries(ServerContext& ctx, const Call& call) {
  auto store = store_of(ctx);
  if (!store) return store.error();
  const httplib::Request& req = call.req;
  core::KbQuery q;
  if (const std::string s = text_param(req, "source"); !s.empty()) {
    q.source = core::parse_kb_source(s);
    if (!q.source)
      return unprocessable("query parameter source: \"" + s +
                           "\" is not expert, reflection or user");
  }
  if (const std::string p = text_param(req, "process"); !p.empty()) {
    q.process = core::parse_kb_process(p);
    if (!q.process)
      return unprocessable("query parameter process: \"" + p + "\" is not explore or exploit");
  }
  q.category = text_param(req, "category");
  q.tag = text_param(req, "tag");
  q.text = text_param(req, "q");
  auto page = int_param(req, "page", 1, 1000000);
  if (!page) return page.error();
  auto limit = int_param(req, "limit", 1, core::kMaxListLimit);
  if (!limit) return limit.error();
  auto after = int_param(req, "after", 0, int64_t(9e15));
  if (!after) return after.error();
  q.page = int(page->value_or(1));
  q.limit = int(limit->value_or(50));
  if (*after) q.after_id = **after;
  if (const std::string order = text_param(req, "order"); !order.empty()) {
    if (order != "newest" && order != "oldest")
      return unprocessable("query parameter order: \"" + order + "\" is not newest or oldest");
    q.newest_first = order == "newest";
  }
  auto result = (*store)->list(q);
  if (!result) return from_kb_error(result.error());
  core::Json entries = core::Json::array();
  for (const core::KbEntry& e : result->entries) entries.push_back(core::kb_entry_to_json(e));
  return Reply::json(
      {{"entries", entries},
       {"total", result->total},
       {"page", result->page},
       {"limit", result->limit},
       {"next_cursor", result->next_cursor ? core::Json(*result->next_cursor) : core::Json()}});
}

Answer create_entry(ServerContext& ctx, const Call& call) {
  auto store = store_of(ctx);
  if (!store) return store.error();
  auto body = json_object_body(call.req);
  if (!body) return body.error();
  auto entry = core::kb_entry_from_json(*body);
  if (!entry) return from_error(entry.error());
  auto stored = (*store)->insert(*entry);
  if (!stored) return from_kb_error(stored.error());
  return entry_reply(*stored, 201)
      .with_header("Location", "/v1/kb/entries/" + std::to_string(stored->id));
}

ApiResult<core::KbEntry> find_entry(core::KbStore& store, const std::string& segment) {
  auto id = id_segment(segment, "knowledge-base entry");
  if (!id) return id.error();
  auto entry = store.get(*id);
  if (!entry) return from_kb_error(entry.error());
  return std::move(entry).value();
}

Answer get_entry(ServerContext& ctx, const Call& call) {
  auto store = store_of(ctx);
  if (!store) return store.error();
  auto entry = find_entry(**store, call.param(0));
  if (!entry) return entry.error();
  if (call.req.get_header_value("If-None-Match") == revision_etag(entry->revision))
    return Reply{304, "", "", {{"ETag", revision_etag(entry->revision)}}};
  return entry_reply(*entry);
}

Answer patch_entry(ServerContext& ctx, const Call& call) {
  auto store = store_of(ctx);
  if (!store) return store.error();
  auto current = find_entry(**store, call.param(0));
  if (!current) return current.error();
  auto expected = if_match_revision(call.req);
  if (!expected) return expected.error();
  if (!expected->allows(current->revision))
    return stale({core::KbErrorKind::Conflict, "entry " + call.param(0),
                  "If-Match names " + asked_revisions(*expected) +
                      ", but the entry is at revision " + std::to_string(current->revision),
                  current->revision});
  auto body = json_object_body(call.req);
  if (!body) return body.error();
  auto patched = core::apply_kb_entry_patch(*current, *body);
  if (!patched) return from_error(patched.error());
  auto stored = (*store)->update(*patched, current->revision);
  if (!stored) return stale(stored.error());
  return entry_reply(*stored);
}

Answer delete_entry(ServerContext& ctx, const Call& call) {
  auto store = store_of(ctx);
  if (!store) return store.error();
  auto current = find_entry(**store, call.param(0));
  if (!current) return current.error();
  auto expected = if_match_revision(call.req);
  if (!expected) return expected.error();
  if (!expected->allows(current->revision))
    return stale({core::KbErrorKind::Conflict, "entry " + call.param(0),
                  "If-Match names " + asked_revisions(*expected) +
                      ", but the entry is at revision " + std::to_string(current->revision),
                  current->revision});
  const std::optional<int64_t> at =
      expected->revisions.empty() ? std::nullopt : std::optional<int64_t>(current->revision);
  if (auto st = (*store)->remove(current->id, at); !st) return stale(st.error());
  return Reply::no_content();
}

// A situation that did not parse; an unknown process is worded as the query parameter's is.
ApiError situation_error(const core::Error& error, const core::Json& situation) {
  const auto process = situation.find("process");
  if (error.where == "situation.process" && process != situation.end() && process->is_string())
    return unprocessable("situation.process: \"" + process->get<std::string>() +
                         "\" is not explore or exploit");
  return from_error(error);
}

Answer nearest_entries(ServerContext& ctx, const Call& call) {
  auto store = store_of(ctx);
  if (!store) return store.error();
  auto body = json_object_body(call.req);
  if (!body) return body.error();
  int k = 8;
  core::Situation situation;
  try {
    const core::JsonView j(*body, "");
    for (auto it = body->begin(); it != body->end(); ++it)
      if (it.key() != "situation" && it.key() != "k")
        j.fail(it.key() + ": unknown field (expected situation or k)");
    auto s = core::situation_from_json(j["situation"]);
    if (!s) return situation_error(s.error(), body->at("situation"));
    situation = std::move(s).value();
    if (auto v = j.get("k")) k = int(v->number_in(1, 100));
  } catch (const core::JsonError& e) {
    return from_error(e.error());
  }
  auto matches = ctx.retriever->nearest(situation, k);
  if (!matches) return from_kb_error(matches.error());
  core::Json out = core::Json::array();
  for (const core::KbMatch& m : *matches)
    out.push_back({{"distance", m.distance}, {"entry", core::kb_entry_to_json(*m.entry)}});
  return Reply::json({{"matches", out}});
}

}  // namespace

void add_kb_routes(Router& r, ServerContext& ctx) {
  ServerContext* c = &ctx;
  r.add("GET", "/v1/kb/entries", [c](const Call& call) { return list_entries(*c, call); });
  r.add("POST", "/v1/kb/entries", [c](const Call& call) { return create_entry(*c, call); });
  r.add("GET", "/v1/kb/entries/{id}", [c](const Call& call) { return get_entry(*c, call); });
  r.add("PATCH", "/v1/kb/entries/{id}", [c](const Call& call) { return patch_entry(*c, call); });
  r.add("DELETE", "/v1/kb/entries/{id}", [c](const Call& call) { return delete_entry(*c, call); });
  r.add("POST", "/v1/kb/nearest", [c](const Call& call) { return nearest_entries(*c, call); });
}

}  // namespace cogddn::web
