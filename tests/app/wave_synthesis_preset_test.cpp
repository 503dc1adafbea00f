// waves.synthesis (issue 25): "deterministic" (the default, the sea of earlier versions) or
// "random_amplitude", only for "jonswap" waves; an unknown value is refused with the allowed ones.
#include <gtest/gtest.h>

#include "app/preset/problem.h"
#include "tests/support/minimal_preset.h"

namespace overtop::app {
namespace {

using test::load_patched;

nlohmann::json jonswap(const nlohmann::json& extra = nlohmann::json::object()) {
  nlohmann::json w = {{"type", "jonswap"}, {"height", 0.02}, {"period", 0.8}, {"depth", 0.3}, {"paddle_x", 0.3}};
  w.merge_patch(extra);
  return {{"waves", w}};
}

TEST(WaveSynthesisPreset, DefaultIsDeterministicAndRandomAmplitudeIsRead) {
  const LoadResult plain = load_patched(jonswap());
  ASSERT_TRUE(plain.preset) << format_problems(plain.problems);
  EXPECT_EQ(plain.preset->spec.waves.type, solver::WaveType::Jonswap);
  EXPECT_EQ(plain.preset->spec.waves.synthesis, solver::WaveSynthesis::Deterministic);
  const LoadResult random = load_patched(jonswap({{"synthesis", "random_amplitude"}, {"seed", 3}}));
  ASSERT_TRUE(random.preset) << format_problems(random.problems);
  EXPECT_EQ(random.preset->spec.waves.synthesis, solver::WaveSynthesis::RandomAmplitude);
  EXPECT_EQ(random.preset->spec.waves.seed, 3u);
  // The sweep's way in: --set waves.seed=2.
  const LoadResult set = load_patched(jonswap(), {"waves.seed=2", "waves.synthesis=random_amplitude"});
  ASSERT_TRUE(set.preset) << format_problems(set.problems);
  EXPECT_EQ(set.preset->spec.waves.seed, 2u);
  EXPECT_EQ(set.preset->spec.waves.synthesis, solver::WaveSynthesis::RandomAmplitude);
}

TEST(WaveSynthesisPreset, UnknownValueAndWrongWaveTypeAreRefused) {
  EXPECT_EQ(format_problems(load_patched(jonswap({{"synthesis", "random"}})).problems),
            "cases/x.json: /waves/synthesis: expected one of \"deterministic\", \"random_amplitude\", found \"random\"\n");
  const std::string regular = format_problems(
      load_patched({{"waves", {{"type", "regular"}, {"height", 0.02}, {"period", 0.8}, {"depth", 0.3}, {"paddle_x", 0.3},
                               {"synthesis", "random_amplitude"}}}})
          .problems);
  EXPECT_NE(regular.find("cases/x.json: /waves/synthesis: expected no \"synthesis\" (only \"jonswap\" waves take it)"),
            std::string::npos)
      << regular;
}

}  // namespace
}  // namespace overtop::app
