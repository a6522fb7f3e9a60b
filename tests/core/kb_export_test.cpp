// The ShareGPT export: the JSON parses back in LLaMA-Factory's layout, every referenced
// image exists, missing frames fall back to text-only, and the answer layout round-trips.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/image.h"
#include "core/common/json_view.h"
#include "core/kb/sharegpt_export.h"
#include "core/kb/store.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::core {
namespace {

namespace fs = std::filesystem;
using test::sample_kb_entry;
using test::TempDir;

int count_of(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

class KbExport : public ::testing::Test {
 protected:
  void SetUp() override {
    auto store = KbStore::open(dir_.file("kb.sqlite"));
    ASSERT_TRUE(store) << store.error().message();
    store_ = std::move(store).value();
    fs::create_directories(dir_.file("frames"));
    Image frame(8, 6, 3);
    frame.at(2, 3)[0] = 200;
    ASSERT_TRUE(write_png(frame, dir_.file("frames/a.png")));

    KbEntry with_frame = sample_kb_entry();
    with_frame.frame_path = "frames/a.png";  // relative to the KB file's folder
    with_frame.description = "A counter.\nA mug on the right.";
    with_frame.decision = {Action::Done};
    with_frame.done_box = PixelBox{100, 120, 160, 200};
    KbEntry missing = sample_kb_entry();
    missing.frame_path = "frames/gone.png";
    KbEntry not_png = sample_kb_entry();
    std::ofstream(dir_.file("frames/text.png")) << "not a png";
    not_png.frame_path = dir_.file("frames/text.png");  // absolute
    KbEntry explore = sample_kb_entry();
    explore.source = KbSource::Reflection;
    explore.situation.process = KbProcess::Explore;
    explore.situation.target_categories.clear();
    explore.target_position_m.reset();
    explore.decision = {Action::RotateLeft, Action::MoveAhead, Action::MoveAhead};
    explore.frame_path = "frames/a.png";
    ids_ = *store_->insert_batch({with_frame, missing, not_png, explore});
  }
  TempDir dir_;
  std::unique_ptr<KbStore> store_;
  std::vector<int64_t> ids_;
};

TEST_F(KbExport, WritesShareGptThatParsesBackWithItsImages) {
  ShareGptExportOptions options;
  options.out_dir = dir_.file("export");
  auto summary = export_sharegpt(*store_, options);
  ASSERT_TRUE(summary) << summary.error().message();
  EXPECT_EQ(summary->samples, 4);
  EXPECT_EQ(summary->with_image, 2);
  EXPECT_EQ(summary->text_only_ids, (std::vector<int64_t>{ids_[1], ids_[2]}));

  auto json = read_json_file(dir_.file("export/cogddn_kb.json"));
  ASSERT_TRUE(json) << json.error().message();
  ASSERT_TRUE(json->is_array());
  ASSERT_EQ(json->size(), 4u);
  for (size_t i = 0; i < json->size(); ++i) {
    const Json& sample = (*json)[i];
    ASSERT_EQ(sample["messages"].size(), 2u);
    EXPECT_EQ(sample["messages"][0]["role"], "user");
    EXPECT_EQ(sample["messages"][1]["role"], "assistant");
    const std::string user = sample["messages"][0]["content"];
    // LLaMA-Factory requires one <image> placeholder per image.
    EXPECT_EQ(count_of(user, "<image>"), int(sample["images"].size())) << i;
    for (const Json& image : sample["images"]) {
      const fs::path file = fs::path(dir_.file("export")) / image.get<std::string>();
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_EQ(fs::file_size(file), fs::file_size(dir_.file("frames/a.png")));
    }
    EXPECT_NE(user.find("Demand: I am thirsty"), std::string::npos);
  }
  EXPECT_EQ((*json)[0]["images"][0], "frames/" + std::to_string(ids_[0]) + ".png");
  const std::string user0 = (*json)[0]["messages"][0]["content"];
  EXPECT_NE(user0.find("Target: Mug"), std::string::npos);
  EXPECT_NE(user0.find("x=0.48, y=-0.60, z=2.20"), std::string::npos) << user0;
  EXPECT_NE(std::string((*json)[3]["messages"][0]["content"]).find("Target: none"),
            std::string::npos);

  // The assistant turn parses back into the entry's D, R and S.
  auto answer = parse_sharegpt_answer(std::string((*json)[0]["messages"][1]["content"]));
  ASSERT_TRUE(answer) << answer.error().message();
  EXPECT_EQ(answer->description, "A counter. A mug on the right.");
  EXPECT_EQ(answer->reasoning, sample_kb_entry().reasoning);
  EXPECT_EQ(answer->decision, std::vector<Action>{Action::Done});
  EXPECT_EQ(answer->done_box, (PixelBox{100, 120, 160, 200}));
  auto explore = parse_sharegpt_answer(std::string((*json)[3]["messages"][1]["content"]));
  ASSERT_TRUE(explore);
  EXPECT_EQ(explore->decision.size(), 3u);
  EXPECT_FALSE(explore->done_box);

  auto info = read_json_file(dir_.file("export/dataset_info.json"));
  ASSERT_TRUE(info);
  const Json& entry = (*info)["cogddn_kb"];
  EXPECT_EQ(entry["file_name"], "cogddn_kb.json");
  EXPECT_EQ(entry["formatting"], "sharegpt");
  EXPECT_EQ(entry["columns"]["messages"], "messages");
  EXPECT_EQ(entry["columns"]["images"], "images");
  EXPECT_EQ(entry["tags"]["role_tag"], "role");
  EXPECT_EQ(entry["tags"]["content_tag"], "content");
  EXPECT_EQ(entry["tags"]["user_tag"], "user");
  EXPECT_EQ(entry["tags"]["assistant_tag"], "assistant");
}

TEST_F(KbExport, KeepsOtherDatasetsAndAppliesTheFilter) {
  fs::create_directories(dir_.file("export"));
  std::ofstream(dir_.file("export/dataset_info.json"))
      << R"({"alpaca_en": {"file_name": "a.json"}})";
  ShareGptExportOptions options;
  options.out_dir = dir_.file("export");
  options.dataset_name = "reflections";
  options.filter.source = KbSource::Reflection;
  options.absolute_image_paths = true;
  auto summary = export_sharegpt(*store_, options);
  ASSERT_TRUE(summary) << summary.error().message();
  EXPECT_EQ(summary->samples, 1);
  auto info = read_json_file(dir_.file("export/dataset_info.json"));
  ASSERT_TRUE(info);
  EXPECT_EQ((*info)["alpaca_en"]["file_name"], "a.json");
  EXPECT_EQ((*info)["reflections"]["file_name"], "reflections.json");
  auto json = read_json_file(dir_.file("export/reflections.json"));
  ASSERT_TRUE(json);
  const std::string image = (*json)[0]["images"][0];
  EXPECT_TRUE(fs::path(image).is_absolute());
  EXPECT_TRUE(fs::exists(image));
}

TEST_F(KbExport, RefusesABadDatasetNameOrInfoFile) {
  ShareGptExportOptions options;
  options.out_dir = dir_.file("export");
  options.dataset_name = "../escape";
  EXPECT_EQ(export_sharegpt(*store_, options).error().kind, KbErrorKind::Invalid);
  options.dataset_name = "ok";
  fs::create_directories(dir_.file("export"));
  std::ofstream(dir_.file("export/dataset_info.json")) << "{ broken";
  auto r = export_sharegpt(*store_, options);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, KbErrorKind::Invalid);
  EXPECT_NE(r.error().message().find("dataset_info.json"), std::string::npos);
}

TEST(ShareGptAnswer, ErrorsNameTheLine) {
  auto r = parse_sharegpt_answer("Description: a room\nReasoning: go\nDecision: MoveAhead, Jump");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "line 3");
  EXPECT_EQ(parse_sharegpt_answer("Description: a\nDecision: Done").error().what,
            "no Reasoning line");
  EXPECT_EQ(parse_sharegpt_answer("Description: a\nReasoning: b\nDecision: Done\nBox: [1, 2]")
                .error()
                .where,
            "line 4");
}

}  // namespace
}  // namespace cogddn::core
