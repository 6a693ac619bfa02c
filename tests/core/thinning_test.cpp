// core/thinning.h against OpenCV's ximgproc::thinning (Zhang-Suen), which it replaces: the same
// skeleton pixel for pixel, on masks from sparse specks to solid blobs and thick strokes.
#include "core/thinning.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

namespace campelo {
namespace {

cv::Mat Reference(const cv::Mat& mask) {
  cv::Mat skeleton;
  cv::ximgproc::thinning(mask, skeleton, cv::ximgproc::THINNING_ZHANGSUEN);
  return skeleton;
}

void ExpectSameSkeleton(const cv::Mat& mask) {
  const cv::Mat ours = ZhangSuenThinning(mask), theirs = Reference(mask);
  ASSERT_EQ(ours.type(), CV_8UC1);
  ASSERT_EQ(ours.size(), theirs.size());
  EXPECT_EQ(cv::countNonZero(ours != theirs), 0);
}

TEST(Thinning, MatchesXimgprocOnThresholdedNoise) {
  cv::RNG rng(7);
  for (double blur : {0.0, 1.5, 4.0})
    for (double level : {0.3, 0.5, 0.7}) {
      cv::Mat noise(157, 203, CV_32F);
      rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
      if (blur > 0) cv::GaussianBlur(noise, noise, cv::Size(), blur);
      cv::normalize(noise, noise, 0, 1, cv::NORM_MINMAX);
      cv::Mat mask = noise > level;
      SCOPED_TRACE(testing::Message() << "blur " << blur << " level " << level);
      ExpectSameSkeleton(mask);
    }
}

TEST(Thinning, MatchesXimgprocOnThickStrokesAndTouchesTheBorder) {
  cv::Mat mask(120, 160, CV_8UC1, cv::Scalar(0));
  cv::line(mask, {0, 10}, {159, 90}, cv::Scalar(255), 7);
  cv::circle(mask, {80, 60}, 30, cv::Scalar(255), 5);
  cv::rectangle(mask, {100, 5}, {150, 40}, cv::Scalar(255), cv::FILLED);
  cv::ellipse(mask, {40, 90}, {25, 12}, 30, 0, 300, cv::Scalar(255), 3);
  ExpectSameSkeleton(mask);
  // A skeleton is one pixel wide: a thick line thins to far fewer pixels than it covers.
  EXPECT_LT(cv::countNonZero(ZhangSuenThinning(mask)), cv::countNonZero(mask) / 3);
}

TEST(Thinning, GreyValuesCountAsSetFromHalfWay) {
  cv::Mat mask(40, 40, CV_8UC1, cv::Scalar(0));
  cv::rectangle(mask, {5, 5}, {34, 20}, cv::Scalar(127), cv::FILLED);
  EXPECT_EQ(cv::countNonZero(ZhangSuenThinning(mask)), 0);
  mask.setTo(cv::Scalar(128), mask > 0);
  ExpectSameSkeleton(mask);
  EXPECT_GT(cv::countNonZero(ZhangSuenThinning(mask)), 0);
}

TEST(Thinning, EmptyAndFullMasks) {
  ExpectSameSkeleton(cv::Mat(1, 1, CV_8UC1, cv::Scalar(255)));
  ExpectSameSkeleton(cv::Mat(3, 3, CV_8UC1, cv::Scalar(255)));
  ExpectSameSkeleton(cv::Mat(50, 60, CV_8UC1, cv::Scalar(0)));
  ExpectSameSkeleton(cv::Mat(50, 60, CV_8UC1, cv::Scalar(255)));
}

}  // namespace
}  // namespace campelo
