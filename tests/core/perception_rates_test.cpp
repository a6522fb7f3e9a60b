// noisy perception's rates as JSON: every rate round-trips, a partial object keeps the rest,
// and bad input names the key.
#include "core/perception/perception_rates.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace cogddn::core {
namespace {

TEST(PerceptionRates, EveryRateRoundTrips) {
  PerceptionSpec spec;
  spec.min_pixels = 80;
  spec.miss_probability_small = 0.7;
  spec.miss_probability_medium = 0.4;
  spec.miss_probability_large = 0.2;
  spec.miss_persistence = 0.6;
  spec.far_m = 3.0;
  spec.far_miss_probability = 0.1;
  spec.center_noise_fraction = 0.09;
  spec.box_noise_fraction = 0.04;
  spec.false_positives_per_frame = 1.1;
  spec.confusion_probability = 0.05;
  spec.confusion_neighbours = 4;
  const Json j = perception_rates_to_json(spec);
  EXPECT_EQ(j.size(), 12u);
  auto back = perception_rates_from_json(JsonView(j, "rates"), PerceptionSpec{});
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(perception_rates_to_json(*back), j);
}

TEST(PerceptionRates, APartialObjectKeepsTheBasesOtherRates) {
  PerceptionSpec base;
  base.far_m = 2.5;
  const Json j = {{"miss_persistence", 0.3}};
  auto spec = perception_rates_from_json(JsonView(j, "rates"), base);
  ASSERT_TRUE(spec);
  EXPECT_DOUBLE_EQ(spec->miss_persistence, 0.3);
  EXPECT_DOUBLE_EQ(spec->far_m, 2.5);
  EXPECT_DOUBLE_EQ(spec->center_noise_fraction, base.center_noise_fraction);
}

TEST(PerceptionRates, BadInputNamesTheKey) {
  const auto error_of = [](const Json& j) {
    auto spec = perception_rates_from_json(JsonView(j, "cfg.json"), PerceptionSpec{});
    EXPECT_FALSE(spec);
    return spec ? std::string() : spec.error().message();
  };
  EXPECT_NE(error_of({{"miss_rate", 0.2}}).find("cfg.json.miss_rate: unknown rate"),
            std::string::npos);
  EXPECT_NE(error_of({{"far_miss_probability", 1.5}}).find("cfg.json.far_miss_probability"),
            std::string::npos);
  EXPECT_NE(error_of({{"min_pixels", 12.5}}).find("whole number"), std::string::npos);
  EXPECT_NE(error_of({{"box_noise_fraction", "a lot"}}).find("cfg.json.box_noise_fraction"),
            std::string::npos);
  // miss_persistence passes the JSON bounds [0, 1] but validate() wants it below 1
  EXPECT_NE(error_of({{"miss_persistence", 1.0}}).find("perception.miss_persistence"),
            std::string::npos);
  EXPECT_NE(error_of(Json::array()).find("expected an object"), std::string::npos);
}

TEST(PerceptionRates, AFileIsReadAndItsErrorsNameIt) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/rates_good.json", bad = dir + "/rates_bad.json";
  std::ofstream(good) << R"({"false_positives_per_frame": 0.5, "miss_probability_large": 0.25})";
  std::ofstream(bad) << R"({"false_positives_per_frame": )";
  auto spec = read_perception_config(good, PerceptionSpec{});
  ASSERT_TRUE(spec) << spec.error().message();
  EXPECT_DOUBLE_EQ(spec->false_positives_per_frame, 0.5);
  EXPECT_DOUBLE_EQ(spec->miss_probability_large, 0.25);
  auto broken = read_perception_config(bad, PerceptionSpec{});
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message().find(bad), std::string::npos);
  auto missing = read_perception_config(dir + "/no_such_rates.json", PerceptionSpec{});
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message().find("no_such_rates.json"), std::string::npos);
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace cogddn::core
