// Controls for a drawing crop — what a scorer must never take for a drawing — and pictures in
// other manners, made here so that the judge's training (evaluate/drawing_judge.h), the
// forced-choice benchmark (evaluate/forced_choice.h) and the deception rate (evaluate/
// deception.h) use the same ones: the sheet's blankest patch, noise at the figure's mean and sd,
// pure noise, blurred, tone-inverted and mirrored copies; phong, toon, lines and paper renders
// of analytic scenes (a sphere, a box, both) that no benchmark candidate shows.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "evaluate/style_profile.h"

namespace campelo {

// The sheet around a crop (the bounding box of the crop and its paper patch) and the region in
// its coordinates: controls change this small image.
struct CropWindow {
  cv::Mat rgb;
  ProfileRegion region;
};
CropWindow CutWindow(const cv::Mat& sheet, const ProfileRegion& region, const std::string& name);
cv::Mat FigureMask(const CropWindow& w);  // CV_8UC1 of the window's size

CropWindow BlankPaper(const CropWindow& w, const cv::Mat& blank);
// The sheet's blankest patch of `size` outside `figures` (empty when there is none).
cv::Mat BlankestPatch(const cv::Mat& sheet, const cv::Size& size, double paper_luma,
                      const std::vector<cv::Rect2d>& figures);
CropWindow Noise(const CropWindow& w, std::mt19937& rng);
CropWindow PureNoise(const CropWindow& w, std::mt19937& rng);
CropWindow Blurred(const CropWindow& w, double share_of_height);
CropWindow Inverted(const CropWindow& w);
CropWindow Mirrored(const CropWindow& w);

// make() with the profile's warnings silenced (a control's doubtful paper is expected).
StyleProfile Quietly(const std::function<StyleProfile()>& make);

struct MannerRender {
  std::string name, group;  // group: the analytic scene (held out together)
  cv::Mat rgb, mask;        // CV_32FC3; CV_8UC1 coverage
};
std::vector<MannerRender> AnalyticMannerRenders(int height);

}  // namespace campelo
