// noisy perception's defaults are the rates scripts/fit_noisy.py fitted to the learned
// detector (results/noisy_fit.json): a refit that is not carried into the code fails here.
#include <gtest/gtest.h>

#include "core/common/json_view.h"
#include "core/perception/perception_rates.h"

namespace cogddn {
namespace {

TEST(NoisyFit, TheDefaultsAreTheCommittedFit) {
  auto fit = core::read_json_file(std::string(COGDDN_SOURCE_DIR) + "/results/noisy_fit.json");
  ASSERT_TRUE(fit) << fit.error().message();
  const core::Json defaults = core::perception_rates_to_json(core::PerceptionSpec{});
  const core::Json& rates = (*fit)["rates"];
  ASSERT_EQ(rates.size(), defaults.size()) << rates.dump();
  for (const auto& [name, value] : defaults.items()) {
    ASSERT_TRUE(rates.contains(name)) << name;
    EXPECT_NEAR(rates[name].get<double>(), value.get<double>(), 1e-9) << name;
  }
}

}  // namespace
}  // namespace cogddn
