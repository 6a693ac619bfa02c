// A JPEG is whole when its marker walk reaches EOI (core/jpeg_markers.h): every prefix of a
// real file is refused, the file itself and the file with data appended are accepted, and
// bytes that are not a JPEG's are never walked past their end.
#include "core/jpeg_markers.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

#include "core/image.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

std::string JpegOfANoisyPicture(const testing::TempDir& dir, bool progressive_like_size) {
  const int w = progressive_like_size ? 301 : 64, h = progressive_like_size ? 203 : 48;
  Image image(w, h, 3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  for (float& v : image.pixels) v = u(rng);
  const std::string path = dir.File("noisy.jpg");
  WriteImage(image, path);
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

TEST(JpegMarkers, EveryPrefixOfAJpegIsCutShortTheWholeFileIsNot) {
  const testing::TempDir dir;
  for (const bool large : {false, true}) {
    const std::string jpeg = JpegOfANoisyPicture(dir, large);
    ASSERT_TRUE(LooksLikeJpeg(jpeg));
    EXPECT_TRUE(JpegReachesItsEnd(jpeg));
    EXPECT_TRUE(JpegReachesItsEnd(jpeg + "appended by a camera\xFF\xD8"));
    size_t accepted = 0;
    for (size_t n = 0; n < jpeg.size(); ++n)
      accepted += JpegReachesItsEnd(std::string_view(jpeg).substr(0, n));
    EXPECT_EQ(accepted, 0u) << "of " << jpeg.size() << " prefixes";
  }
  EXPECT_FALSE(LooksLikeJpeg("\x89PNG"));
  EXPECT_FALSE(JpegReachesItsEnd(""));
  EXPECT_FALSE(JpegReachesItsEnd("\xFF\xD8\xFF"));
  EXPECT_FALSE(JpegReachesItsEnd(std::string("\xFF\xD8\xFF\xE0\x00\x01", 6)));  // length < 2
  EXPECT_FALSE(JpegReachesItsEnd(std::string("\xFF\xD8\xFF\xE0\xFF\xFF", 6)));  // past the end
  EXPECT_TRUE(JpegReachesItsEnd(std::string("\xFF\xD8\xFF\xFF\xD9", 5)));       // fill, EOI
}

}  // namespace
}  // namespace campelo
