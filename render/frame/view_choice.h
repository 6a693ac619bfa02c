// Choosing a default view that shows the object. A scan whose orientation is known (Igea; or
// Nefertiti given --model-up) reads best from the front, but a mesh from elsewhere may face the
// camera flat-on (a CAD part seen as a 2-D cut-out) or end-on (a rocker arm seen as a small
// disc). `--view auto` keeps the front view unless another azimuth around the up axis shows
// clearly more of the object: each candidate view is traced at low resolution and scored by the
// share of the frame it covers times the share of that cover not facing the camera squarely
// (a surface seen square-on shows its outline and nothing of its relief).
#pragma once

#include <string>
#include <vector>

#include "render/frame/renderer.h"
#include "render/view/view.h"

namespace campelo {

struct ViewCandidate {
  float azimuth_deg = 0;
  double coverage = 0;  // share of the framed image the object covers
  double facing = 0;    // share of that cover within 15° of facing the camera squarely
  double Score() const { return coverage * (1.0 - facing); }
};

struct AutoView {
  float azimuth_deg = 0;
  bool front_kept = true;
  std::vector<ViewCandidate> candidates;  // azimuths 0, 45, …, 315
};

// The view's elevation and framing are kept; only the azimuth is chosen. The front (azimuth 0)
// is kept unless another azimuth scores more than 1 / keep_front times as much ("clearly more":
// twice, by default; Igea's side views score 1.3 times her front).
AutoView ChooseAutoView(const Renderer& renderer, const View& view, double keep_front = 0.5);

}  // namespace campelo
