#include "render/frame/view_choice.h"

#include <algorithm>
#include <cmath>

namespace campelo {

AutoView ChooseAutoView(const Renderer& renderer, const View& view, double keep_front) {
  constexpr int kSize = 96;                                // enough to measure shares of a frame
  const float cos_square = std::cos(glm::radians(15.0f));  // "facing the camera squarely"
  const std::vector<glm::vec3>& face_normals = renderer.mesh().FaceNormals();
  AutoView result;
  std::vector<RayHit> hits;
  for (int k = 0; k < 8; ++k) {
    View v = view;
    v.width = v.height = kSize;
    v.azimuth_deg = 45.0f * float(k);
    // One orthographic frame for every candidate (the bounding sphere's diameter), so that
    // coverage compares projected areas; auto-framing would zoom each view to fill it.
    v.ortho_height = 2.0f * renderer.bounds().Radius();
    const Camera camera = v.CameraFor(renderer.bounds());
    renderer.TraceVisibility(camera, &hits);
    const glm::vec3 forward = camera.Forward();
    size_t covered = 0, square = 0;
    for (const RayHit& hit : hits) {
      if (hit.prim == kNoFace) continue;
      ++covered;
      square += std::abs(glm::dot(face_normals[hit.prim], forward)) > cos_square;
    }
    ViewCandidate c;
    c.azimuth_deg = *v.azimuth_deg;
    c.coverage = double(covered) / double(hits.size());
    c.facing = covered ? double(square) / double(covered) : 1.0;
    result.candidates.push_back(c);
  }
  const auto best = std::max_element(
      result.candidates.begin(), result.candidates.end(),
      [](const ViewCandidate& a, const ViewCandidate& b) { return a.Score() < b.Score(); });
  result.front_kept = result.candidates[0].Score() >= keep_front * best->Score();
  result.azimuth_deg = result.front_kept ? 0.0f : best->azimuth_deg;
  return result;
}

}  // namespace campelo
