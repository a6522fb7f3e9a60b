// A step's detections against the truth, as the studios draw them.
#include <gtest/gtest.h>

#include "core/perception/detection_metrics.h"

namespace cogddn::core {
namespace {

Detection det(const std::string& category, PixelBox box, long pixels, double score = 1) {
  Detection d;
  d.category = category;
  d.box = box;
  d.pixels = pixels;
  d.score = score;
  return d;
}

TEST(TruthItems, EachPredictionIsTrueOrFalseAndUnfoundObjectsAreMisses) {
  const std::vector<Detection> truth = {det("Mug", {10, 10, 30, 30}, 300),
                                        det("Sofa", {100, 50, 200, 120}, 5000),
                                        det("Pen", {40, 40, 44, 48}, 20)};  // under 50 px
  const std::vector<Detection> predicted = {
      det("Mug", {12, 10, 30, 30}, 280, 0.9),   // IoU 0.9 with the Mug
      det("Mug", {11, 11, 30, 30}, 290, 0.5),   // the Mug is taken: a false positive
      det("Chair", {100, 50, 200, 120}, 5000),  // right place, wrong category
      det("Pen", {40, 40, 44, 48}, 20, 0.8)};   // matches an object too small to count
  const std::vector<TruthItem> items = truth_items(truth, predicted);
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0].kind, TruthItem::Kind::TruePositive);
  EXPECT_EQ(items[0].detection, 0);
  EXPECT_NEAR(items[0].iou, 0.9, 0.01);
  EXPECT_EQ(items[0].pixels, 300);
  EXPECT_EQ(items[1].kind, TruthItem::Kind::FalsePositive);
  EXPECT_EQ(items[1].detection, 1);
  EXPECT_EQ(items[2].kind, TruthItem::Kind::FalsePositive);
  EXPECT_EQ(items[2].category, "Chair");
  EXPECT_EQ(items[3].kind, TruthItem::Kind::Miss);
  EXPECT_EQ(items[3].category, "Sofa");
  EXPECT_EQ(items[3].box.x1, 200);
  EXPECT_STREQ(truth_kind_name(items[3].kind), "miss");
}

TEST(TruthItems, TheHigherScoreTakesTheObjectWhateverTheOrder) {
  const std::vector<Detection> truth = {det("Cup", {0, 0, 20, 20}, 400)};
  const std::vector<Detection> predicted = {det("Cup", {0, 0, 20, 16}, 320, 0.4),
                                            det("Cup", {0, 0, 20, 19}, 380, 0.7)};
  const std::vector<TruthItem> items = truth_items(truth, predicted);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].kind, TruthItem::Kind::FalsePositive);  // detection 0, the weaker
  EXPECT_EQ(items[1].kind, TruthItem::Kind::TruePositive);
  EXPECT_EQ(items[1].detection, 1);
}

}  // namespace
}  // namespace cogddn::core
