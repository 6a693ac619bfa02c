// Golden-image regression of the default scene, with a tolerance: catches unintended changes to
// any stage. The `paper` preset keeps the §3 look of the first release (paper_256.png); the
// default `campelo` style has its own (default_256.png). Regenerate (after an intended change, and
// after looking at it) with
//   build/campelo render --size 256x256 -o tests/golden/default_256.png
//   build/campelo render --size 256x256 --preset section3 -o tests/golden/paper_256.png
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/jobs/render_job.h"
#include "core/image.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

void ExpectMatchesGolden(const std::string& preset, const std::string& golden_name) {
  testing::TempDir dir;
  RenderJobOptions options;
  options.view.width = options.view.height = 256;
  options.preset = preset;
  options.output_path = dir.File("default.png");
  RunRenderJob(options);
  const Image got = ReadImage(options.output_path);
  const Image golden = ReadImage(std::string(CAMPELO_GOLDEN_DIR) + "/" + golden_name);
  ASSERT_EQ(got.width, golden.width);
  ASSERT_EQ(got.height, golden.height);
  ASSERT_EQ(got.channels, golden.channels);
  double sum = 0.0;
  size_t large = 0;
  for (size_t i = 0; i < got.pixels.size(); ++i) {
    const float d = std::abs(got.pixels[i] - golden.pixels[i]);
    sum += d;
    large += d > 0.1f;
  }
  EXPECT_LT(sum / got.pixels.size(), 0.004) << golden_name << ": mean absolute difference";
  EXPECT_LT(double(large) / got.pixels.size(), 0.003)
      << golden_name << ": fraction of values off by more than 0.1";
}

TEST(Golden, DefaultSceneMatchesWithinTolerance) { ExpectMatchesGolden("", "default_256.png"); }

TEST(Golden, PaperPresetKeepsTheFirstReleasesLook) {
  ExpectMatchesGolden("section3", "paper_256.png");
}

}  // namespace
}  // namespace campelo
