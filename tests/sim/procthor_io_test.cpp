#include "sim/house/procthor_io.h"

#include <gtest/gtest.h>

#include <zlib.h>
#include <filesystem>
#include <fstream>

#include "tests/test_paths.h"

namespace cogddn::sim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shared_house_files() {
  std::vector<std::string> out;
  for (auto& e : fs::recursive_directory_iterator(test::shared_data("procthor/houses")))
    if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::shared_ptr<const AssetDatabase> procthor_db() {
  static auto db = [] {
    auto r = AssetDatabase::load(test::shared_data("procthor/databases/asset-database.json"));
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
    return std::make_shared<const AssetDatabase>(std::move(r).value());
  }();
  return db;
}

size_t count_objects(const Json& list) {
  size_t n = 0;
  for (const Json& o : list) n += 1 + (o.contains("children") ? count_objects(o["children"]) : 0);
  return n;
}

TEST(ProcthorIo, EverySharedHouseLoadsWithTheCountsItsFileHolds) {
  COGDDN_NEEDS_SHARED_DATA();
  const auto files = shared_house_files();
  ASSERT_GE(files.size(), 15u);
  AssetResolver resolver(core::CategoryTable::builtin(), procthor_db());
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    auto raw = core::read_json_file(f);
    ASSERT_TRUE(raw.ok());
    auto house = load_house(f, resolver);
    ASSERT_TRUE(house.ok()) << house.error().message();
    EXPECT_EQ(house->rooms.size(), (*raw)["rooms"].size());
    EXPECT_EQ(house->walls.size(), (*raw)["walls"].size());
    EXPECT_EQ(house->doors.size(), (*raw)["doors"].is_null() ? 0 : (*raw)["doors"].size());
    EXPECT_EQ(house->windows.size(), (*raw)["windows"].is_null() ? 0 : (*raw)["windows"].size());
    EXPECT_EQ(house->objects.size(), count_objects((*raw)["objects"]));
    EXPECT_EQ(house->doors_null, (*raw)["doors"].is_null());
    for (const Object& o : house->objects) EXPECT_GT(o.size_m.x, 0) << o.id;
  }
}

TEST(ProcthorIo, SavingALoadedHouseKeepsEveryField) {
  COGDDN_NEEDS_SHARED_DATA();
  AssetResolver resolver(core::CategoryTable::builtin(), procthor_db());
  for (const std::string& f : shared_house_files()) {
    SCOPED_TRACE(f);
    auto raw = core::read_json_file(f);
    auto house = load_house(f, resolver);
    ASSERT_TRUE(house.ok());
    EXPECT_EQ(house_to_json(*house), *raw);
  }
}

TEST(ProcthorIo, AssetPrefixesNameTheSameTypeAsTheDatabase) {
  COGDDN_NEEDS_SHARED_DATA();
  // Without --asset-db the type comes from the id; it must agree with ProcTHOR's table.
  auto raw = core::read_json_file(test::shared_data("procthor/databases/asset-database.json"));
  ASSERT_TRUE(raw.ok());
  const auto& table = core::CategoryTable::builtin();
  int total = 0, wrong = 0;
  for (auto it = raw->begin(); it != raw->end(); ++it)
    for (const Json& a : it.value()) {
      ++total;
      const std::string id = a["assetId"];
      const core::Category* c = table.category_of_asset(id);
      if (!c || c->name != it.key()) {
        ++wrong;
        ADD_FAILURE() << id << " -> " << (c ? c->name : "none") << ", expected " << it.key();
      }
    }
  EXPECT_EQ(total, 1653);
  EXPECT_EQ(wrong, 0);
}

TEST(ProcthorIo, LoadsWithoutAnAssetDatabase) {
  COGDDN_NEEDS_SHARED_DATA();
  auto house =
      load_house(test::shared_data("procthor/houses/zhiyuan-gao_procthor/houses_20/house_0.json"),
                 AssetResolver());
  ASSERT_TRUE(house.ok()) << house.error().message();
  EXPECT_EQ(house->objects[0].category, "Dresser");
  EXPECT_TRUE(house->agent_start().has_value());
}

core::Result<House> parse_text(const std::string& text) {
  auto json = core::parse_json_text(text, "bad.json");
  if (!json) return json.error();
  return parse_house(*json, "bad.json", AssetResolver());
}

const char* kMinimalRoom =
    R"({"id":"room|1","roomType":"Kitchen","floorPolygon":[{"x":0,"y":0,"z":0},{"x":0,"y":0,"z":3},{"x":3,"y":0,"z":3}]})";

TEST(ProcthorIo, ErrorsNameTheFileAndTheJsonPath) {
  auto r = parse_text(
      std::string(R"({"rooms":[)") + kMinimalRoom +
      R"(,{"id":"room|2","roomType":"Bedroom","floorPolygon":[{"x":0,"z":0}]}],"walls":[]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "bad.json: rooms[1].floorPolygon: needs at least 3 points (a floor), has 1");

  r = parse_text(
      std::string(R"({"rooms":[)") + kMinimalRoom +
      R"(],"walls":[],"objects":[{"id":"a","assetId":"Mug_1","position":{"x":1,"y":"high","z":1}}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "bad.json: objects[0].position.y: expected a number, got a string");

  r = parse_text(
      std::string(R"({"rooms":[)") + kMinimalRoom +
      R"(],"walls":[],"objects":[{"id":"a","assetId":"Spaceship_1","position":{"x":1,"y":1,"z":1}}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("objects[0].assetId: unknown asset \"Spaceship_1\""),
            std::string::npos)
      << r.error().message();

  // fuzz/corpus/house_loader/crash_far_object_position.json: a far-off object overflowed the
  // navigation raster's indices
  r = parse_text(
      std::string(R"({"rooms":[)") + kMinimalRoom +
      R"(],"walls":[],"objects":[{"id":"a","assetId":"Mug_1","position":{"x":7.7e76,"y":1,"z":1}}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "bad.json: objects[0].position.x: value 7.7e+76 outside [-10000, 10000]");

  // crash_agent_position_not_object.json: the start pose used to be read only when a run began
  r = parse_text(std::string(R"({"metadata":{"agent":{"position":true}},"rooms":[)") +
                 kMinimalRoom + R"(],"walls":[]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(),
            "bad.json: metadata.agent.position: expected an object with \"x\", got a boolean");

  r = parse_text(R"({"rooms":[], "walls": 3})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "bad.json: walls: expected an array, got a number");

  r = parse_text(R"({"rooms":[)");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("bad.json: invalid JSON"), std::string::npos);

  r = parse_text(
      std::string(R"({"rooms":[)") + kMinimalRoom +
      R"(],"walls":[],"doors":[{"id":"d","assetId":"Doorway_1","room0":"room|1","room1":"room|1","wall0":"w","wall1":"w","holePolygon":[]}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "bad.json: doors[0].wall0: no wall \"w\" in this house");
}

TEST(ProcthorIo, ReadsCollectionsPlainAndGzipByIndex) {
  COGDDN_NEEDS_SHARED_DATA();
  const std::string a =
      test::shared_data("procthor/houses/zhiyuan-gao_procthor/houses_20/house_0.json");
  const std::string b = test::shared_data("procthor/houses/zhiyuan-gao_procthor/house_100.json");
  const fs::path dir = fs::temp_directory_path() / ("cogddn_coll_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string lines;
  for (const std::string& f : {a, b}) lines += core::read_json_file(f)->dump() + "\n";
  { std::ofstream(dir / "h.jsonl") << lines; }
  gzFile gz = gzopen((dir / "h.jsonl.gz").c_str(), "wb");
  gzwrite(gz, lines.data(), unsigned(lines.size()));
  gzclose(gz);
  AssetResolver resolver(core::CategoryTable::builtin(), procthor_db());
  for (const char* name : {"h.jsonl", "h.jsonl.gz"}) {
    const std::string path = (dir / name).string();
    EXPECT_EQ(count_collection(path).value(), 2u);
    auto second = load_house(path + "#1", resolver);
    ASSERT_TRUE(second.ok()) << second.error().message();
    EXPECT_EQ(second->rooms.size(), 2u);
    EXPECT_EQ(second->source, path + "#1");
    auto missing = load_house(path + "#5", resolver);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().message(), path + ": has no house #5");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cogddn::sim
