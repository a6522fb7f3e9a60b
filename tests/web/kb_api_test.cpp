// /v1/kb through a real HTTP client: create, list with filters and paging, get with its
// ETag, merge-patch and delete guarded by If-Match (428 without it, 412 when stale), and
// nearest-neighbour queries.
#include "tests/web/web_test_support.h"

namespace cogddn::web {
namespace {

using test::expect_error;
using test::post_json;
using test::TempDir;
using test::TestServer;

core::Json entry(const std::string& demand, const std::string& category, double bearing_deg,
                 const std::string& decision = "RotateRight") {
  return {{"demand", demand},
          {"situation",
           {{"process", "exploit"},
            {"target_categories", {category}},
            {"target_bearing_deg", bearing_deg},
            {"target_distance_m", 2.0},
            {"free_ahead_m", {2, 2, 2, 2, 2, 2, 2, 2, 2}},
            {"obstacle_flag", false},
            {"horizon_deg", 0}}},
          {"description", "A " + category + " ahead."},
          {"reasoning", "Turn toward the " + category + "."},
          {"decision", {decision}},
          {"tags", {"test"}}};
}

class KbApi : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<TestServer>(test::test_spec(dir_));
    c_ = server_->client();
  }
  int64_t add(const core::Json& e) {
    auto r = post_json(*c_, "/v1/kb/entries", e);
    EXPECT_TRUE(r);
    if (!r) return 0;
    EXPECT_EQ(r->status, 201) << r->body;
    const core::Json j = test::body_json(r);
    EXPECT_EQ(r->get_header_value("ETag"), "\"1\"");
    EXPECT_EQ(r->get_header_value("Location"),
              "/v1/kb/entries/" + std::to_string(j.value("id", 0)));
    return j.value("id", int64_t(0));
  }
  std::string path(int64_t id) const { return "/v1/kb/entries/" + std::to_string(id); }
  httplib::Result patch(int64_t id, const core::Json& body, const std::string& if_match) {
    httplib::Headers h;
    if (!if_match.empty()) h.emplace("If-Match", if_match);
    return c_->Patch(path(id).c_str(), h, body.dump(), "application/merge-patch+json");
  }
  httplib::Result remove(int64_t id, const std::string& if_match) {
    httplib::Headers h;
    if (!if_match.empty()) h.emplace("If-Match", if_match);
    return c_->Delete(path(id).c_str(), h);
  }
  TempDir dir_;
  std::unique_ptr<TestServer> server_;
  std::unique_ptr<httplib::Client> c_;
};

TEST_F(KbApi, CreatedEntriesCanBeReadWithTheirRevisionAsETag) {
  const int64_t id = add(entry("I am thirsty", "Cup", 10));
  ASSERT_GT(id, 0);
  auto r = c_->Get(path(id).c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("ETag"), "\"1\"");
  const core::Json j = test::body_json(r);
  EXPECT_EQ(j["source"], "user");
  EXPECT_EQ(j["revision"], 1);
  EXPECT_EQ(j["decision"], core::Json::array({"RotateRight"}));
  auto same = c_->Get(path(id).c_str(), {{"If-None-Match", "\"1\""}});
  ASSERT_TRUE(same);
  EXPECT_EQ(same->status, 304);
  expect_error(c_->Get(path(id + 100).c_str()), 404, "not_found");
  expect_error(c_->Get("/v1/kb/entries/abc"), 404, "not_found");
}

TEST_F(KbApi, InvalidEntriesAre422AndNameTheField) {
  core::Json bad = entry("x", "Cup", 0);
  bad["decision"] = {"Jump"};
  const core::Json e = expect_error(post_json(*c_, "/v1/kb/entries", bad), 422, "invalid");
  EXPECT_NE(e["message"].get<std::string>().find("decision"), std::string::npos);
  core::Json no_situation = entry("x", "Cup", 0);
  no_situation.erase("situation");
  expect_error(post_json(*c_, "/v1/kb/entries", no_situation), 422, "invalid");
  expect_error(c_->Post("/v1/kb/entries", "{", "application/json"), 400, "bad_request");
}

TEST_F(KbApi, ListingFiltersAndPages) {
  add(entry("I am thirsty", "Cup", 10));
  add(entry("I want to read", "Book", -20));
  add(entry("I am thirsty again", "Mug", 5));
  core::Json expert = entry("expert one", "Cup", 0);
  expert["source"] = "expert";
  add(expert);
  auto list = [&](const std::string& q) {
    return test::body_json(c_->Get(("/v1/kb/entries" + q).c_str()));
  };
  EXPECT_EQ(list("")["total"], 4);
  EXPECT_EQ(list("?q=thirsty")["total"], 2);
  EXPECT_EQ(list("?category=cup")["total"], 2);
  EXPECT_EQ(list("?source=expert")["total"], 1);
  EXPECT_EQ(list("?tag=TEST")["total"], 4);
  EXPECT_EQ(list("?process=explore")["total"], 0);
  const core::Json page2 = list("?limit=3&page=2");
  EXPECT_EQ(page2["total"], 4);
  EXPECT_EQ(page2["entries"].size(), 1u);
  EXPECT_EQ(page2["page"], 2);
  const core::Json newest = list("?order=newest&limit=1");
  EXPECT_EQ(newest["entries"][0]["demand"], "expert one");
  const core::Json first = list("?limit=2");
  ASSERT_TRUE(first["next_cursor"].is_number());
  const core::Json rest =
      list("?limit=2&after=" + std::to_string(first["next_cursor"].get<int64_t>()));
  EXPECT_EQ(rest["entries"].size(), 2u);
  EXPECT_EQ(rest["entries"][0]["demand"], "I am thirsty again");
  expect_error(c_->Get("/v1/kb/entries?source=oracle"), 422, "invalid");
  expect_error(c_->Get("/v1/kb/entries?limit=0"), 422, "invalid");
  expect_error(c_->Get("/v1/kb/entries?page=two"), 422, "invalid");
  expect_error(c_->Get("/v1/kb/entries?order=random"), 422, "invalid");
}

TEST_F(KbApi, PatchNeedsIfMatchAndMovesTheRevision) {
  const int64_t id = add(entry("I am thirsty", "Cup", 10));
  const core::Json e =
      expect_error(patch(id, {{"reasoning", "changed"}}, ""), 428, "precondition_required");
  EXPECT_NE(e["message"].get<std::string>().find("If-Match"), std::string::npos);
  expect_error(patch(id, {{"reasoning", "changed"}}, "yesterday"), 400, "bad_request");
  auto r = patch(id, {{"reasoning", "Corrected by hand."}, {"tags", {"checked"}}}, "\"1\"");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("ETag"), "\"2\"");
  const core::Json j = test::body_json(r);
  EXPECT_EQ(j["reasoning"], "Corrected by hand.");
  EXPECT_EQ(j["tags"], core::Json::array({"checked"}));
  EXPECT_EQ(j["description"], "A Cup ahead.");  // untouched by the merge patch
  EXPECT_EQ(j["revision"], 2);
  // Read-only fields and invalid values are refused without a change.
  expect_error(patch(id, {{"id", 99}}, "\"2\""), 422, "invalid");
  expect_error(patch(id, {{"decision", {"Fly"}}}, "2"), 422, "invalid");
  expect_error(c_->Patch(path(id).c_str(), {{"If-Match", "\"2\""}}, "[1]", "application/json"),
               400);
  EXPECT_EQ(test::body_json(c_->Get(path(id).c_str()))["revision"], 2);
  // A weak or unquoted ETag names the same revision; "*" skips the check.
  EXPECT_EQ(patch(id, {{"demand", "w"}}, "W/\"2\"")->status, 200);
  EXPECT_EQ(patch(id, {{"demand", "star"}}, "*")->status, 200);
  expect_error(patch(id + 50, {{"demand", "x"}}, "\"1\""), 404);
}

TEST_F(KbApi, TwoEditorsCannotOverwriteEachOther) {
  const int64_t id = add(entry("I am thirsty", "Cup", 10));
  auto alice = server_->client(), bob = server_->client();
  const std::string etag = alice->Get(path(id).c_str())->get_header_value("ETag");
  EXPECT_EQ(bob->Get(path(id).c_str())->get_header_value("ETag"), etag);
  auto first = alice->Patch(path(id).c_str(), {{"If-Match", etag}}, R"({"reasoning": "Alice's"})",
                            "application/merge-patch+json");
  ASSERT_EQ(first->status, 200);
  auto second = bob->Patch(path(id).c_str(), {{"If-Match", etag}}, R"({"reasoning": "Bob's"})",
                           "application/merge-patch+json");
  const core::Json e = expect_error(second, 412, "precondition_failed");
  EXPECT_EQ(e["current_revision"], 2);
  EXPECT_EQ(test::body_json(c_->Get(path(id).c_str()))["reasoning"], "Alice's");
}

TEST_F(KbApi, DeleteNeedsTheCurrentRevision) {
  const int64_t id = add(entry("I am thirsty", "Cup", 10));
  expect_error(remove(id, ""), 428, "precondition_required");
  ASSERT_EQ(patch(id, {{"demand", "changed"}}, "\"1\"")->status, 200);
  const core::Json e = expect_error(remove(id, "\"1\""), 412, "precondition_failed");
  EXPECT_EQ(e["current_revision"], 2);
  auto r = remove(id, "\"2\"");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 204);
  expect_error(c_->Get(path(id).c_str()), 404, "not_found");
  expect_error(remove(id, "\"2\""), 404, "not_found");
}

TEST_F(KbApi, AnIfMatchListHoldsWhenAnyOfItsRevisionsIsCurrent) {
  const int64_t id = add(entry("I am thirsty", "Cup", 10));
  EXPECT_EQ(patch(id, {{"demand", "listed"}}, "\"7\", \"1\"")->status, 200);  // now at 2
  const core::Json e = expect_error(patch(id, {{"demand", "x"}}, "\"1\", \"3\""), 412);
  EXPECT_EQ(e["current_revision"], 2);
  EXPECT_NE(e["message"].get<std::string>().find("revisions 1, 3"), std::string::npos) << e;
  const core::Json bad = expect_error(patch(id, {{"demand", "x"}}, "\"2\", soon"), 400);
  EXPECT_EQ(bad["message"], "If-Match: soon is not an entry revision such as \"3\"") << bad;
}

TEST_F(KbApi, NearestFindsTheClosestSituation) {
  const int64_t left = add(entry("left", "Cup", -60, "RotateLeft"));
  const int64_t right = add(entry("right", "Cup", 55, "RotateRight"));
  core::Json query = entry("q", "Cup", 50)["situation"];
  auto r = post_json(*c_, "/v1/kb/nearest", {{"situation", query}, {"k", 2}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const core::Json m = test::body_json(r)["matches"];
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0]["entry"]["id"], right);
  EXPECT_EQ(m[1]["entry"]["id"], left);
  EXPECT_LT(m[0]["distance"].get<double>(), m[1]["distance"].get<double>());
  query["process"] = "wander";
  expect_error(post_json(*c_, "/v1/kb/nearest", {{"situation", query}}), 422, "invalid");
  expect_error(post_json(*c_, "/v1/kb/nearest", {{"k", 3}}), 422, "invalid");
}

TEST(KbApiWithoutStore, KnowledgeBaseRoutesSayThereIsNone) {
  TempDir dir;
  ServerSpec spec = test::test_spec(dir);
  spec.kb_path.clear();
  TestServer s(spec);
  auto c = s.client();
  const core::Json e = expect_error(c->Get("/v1/kb/entries"), 503, "no_kb");
  EXPECT_NE(e["message"].get<std::string>().find("--kb"), std::string::npos);
  expect_error(post_json(*c, "/v1/kb/entries", entry("x", "Cup", 0)), 503, "no_kb");
  EXPECT_TRUE(test::body_json(c->Get("/v1/health"))["kb"].is_null());
}

}  // namespace
}  // namespace cogddn::web
