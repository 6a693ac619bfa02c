#include "render/media/shadow_map.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/float_to_int.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace campelo {
namespace {

// The PCF window's taps (side × side texels from `row`, rows `stride` apart) whose depth is
// below `below`, eight texels of a row at a time: the 25 taps were a third of the stage. Reads
// 8 texels of each row, so the caller keeps 8 within the map.
int TapsBelowEightWide(const uint16_t* row, int stride, int side, int below) {
#if defined(__SSE2__)
  // SSE2 compares 16-bit lanes as signed: both sides moved by 0x8000 compare as unsigned.
  const __m128i flip = _mm_set1_epi16(short(0x8000));
  const __m128i limit = _mm_set1_epi16(short(below ^ 0x8000));
  __m128i count = _mm_setzero_si128();  // per lane, the rows whose texel fails (as −1 each)
  for (int dy = 0; dy < side; ++dy, row += stride) {
    const __m128i q = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row)), flip);
    count = _mm_sub_epi16(count, _mm_cmplt_epi16(q, limit));
  }
  // The window's lanes only, summed in pairs into four 32-bit lanes, then across.
  const __m128i lane = _mm_set_epi16(7, 6, 5, 4, 3, 2, 1, 0);
  const __m128i inside = _mm_cmplt_epi16(lane, _mm_set1_epi16(short(side)));
  const __m128i sums = _mm_madd_epi16(_mm_and_si128(count, inside), _mm_set1_epi16(1));
  const __m128i halves = _mm_add_epi32(sums, _mm_shuffle_epi32(sums, _MM_SHUFFLE(1, 0, 3, 2)));
  return _mm_cvtsi128_si32(
      _mm_add_epi32(halves, _mm_shuffle_epi32(halves, _MM_SHUFFLE(2, 3, 0, 1))));
#else
  int failed = 0;
  for (int dy = 0; dy < side; ++dy, row += stride)
    for (int dx = 0; dx < side; ++dx) failed += int(row[dx]) < below;
  return failed;
#endif
}

}  // namespace

void BuildShadowMap(const RayScene& scene, const Bounds3& bounds, const glm::vec3& to_light,
                    int viewport_width, int viewport_height, const ShadowStyle& style,
                    ShadowMap* out) {
  ShadowMap& map = *out;
  map.to_light = glm::normalize(to_light);
  const glm::vec3 center = bounds.Center();
  const float radius = std::max(bounds.Radius(), 1e-6f) * 1.01f;
  Camera& view = map.light_view;
  // At most kMaxShadowMapSide texels a side: a print-size sheet at map_scale 2 would otherwise
  // take a 16384² map (1 GiB); PCF's radius then covers more of the sheet's pixels.
  const float map_scale =
      std::min(style.map_scale,
               float(kMaxShadowMapSide) / float(std::max({viewport_width, viewport_height, 1})));
  view.width = std::max(1, int(std::lround(viewport_width * map_scale)));
  view.height = std::max(1, int(std::lround(viewport_height * map_scale)));
  const float aspect = float(view.width) / float(view.height);
  view.ortho_height = 2.0f * radius * std::max(1.0f, 1.0f / aspect);
  view.target = center;
  view.eye = center + map.to_light * (2.0f * radius);
  view.up = std::abs(map.to_light.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  map.texel_world = view.ortho_height / float(view.height);
  // The light's eye is 2 radii from the centre: the scene lies between 1 and 3 radii from it.
  map.depth_near = radius;
  map.depth_step = 2.0f * radius / 65534.0f;
  // orthographic: the hit distance is the depth
  scene.TraceDepth(view, map.depth_near, map.depth_step, &map.depth);
}

void FilteredShadow(const GBuffer& g, const ShadowMap& map, const ShadowStyle& style,
                    std::vector<float>* shadow_out) {
  std::vector<float>& shadow = *shadow_out;
  shadow.assign(size_t(g.width) * g.height, 0.0f);
  const CameraFrame view = map.light_view.Frame();
  const int map_w = map.light_view.width, map_h = map.light_view.height;
  const int r = style.pcf_radius;
  const float taps = float((2 * r + 1) * (2 * r + 1));
  const PixelRect box = g.CoveredBox();  // the receivers; the rest stays unshadowed
  const bool eight_wide = 2 * r + 1 <= 8;
  tbb::parallel_for(box.y0, box.y1, [&](int y) {
    for (int x = box.x0; x < box.x1; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) continue;
      const glm::vec3 p = view.Project(g.Position(x, y));
      // Slope-scaled bias: a surface at a grazing angle to the light spans many depth units per
      // texel, and the PCF taps reach further from the receiver point.
      const float cos_theta = std::clamp(glm::dot(g.normal[i], map.to_light), 0.05f, 1.0f);
      const float tan_theta = std::min(std::sqrt(1.0f - cos_theta * cos_theta) / cos_theta, 10.0f);
      const float bias =
          map.texel_world * (style.bias_texels + style.slope_bias * tan_theta * (1.0f + r));
      const int cx = FloorToInt(p.x), cy = FloorToInt(p.y);
      // The receiver's depth in the map's steps: a texel q occludes it when q < receiver, that
      // is q < ceil(receiver), so the taps compare integers (an empty texel's 65535 never does).
      const float receiver = (p.z - bias - map.depth_near) / map.depth_step;
      const int below = CeilToInt(std::clamp(receiver, 0.0f, 65535.0f));
      if (eight_wide && cx >= r && cy >= r && cx - r + 8 <= map_w && cy + r < map_h) {
        const uint16_t* row = &map.depth[size_t(cy - r) * map_w + (cx - r)];
        shadow[i] = float(TapsBelowEightWide(row, map_w, 2 * r + 1, below)) / taps;
        continue;
      }
      int failed = 0;
      if (cx >= r && cy >= r && cx + r < map_w && cy + r < map_h) {
        // Inside the map (near its right edge, or a window wider than 8): no bounds checks.
        const uint16_t* row = &map.depth[size_t(cy - r) * map_w + (cx - r)];
        for (int dy = 0; dy <= 2 * r; ++dy, row += map_w)
          for (int dx = 0; dx <= 2 * r; ++dx) failed += int(row[dx]) < below;
        shadow[i] = float(failed) / taps;
        continue;
      }
      for (int dy = -r; dy <= r; ++dy) {
        const int sy = cy + dy;
        if (sy < 0 || sy >= map_h) continue;
        for (int dx = -r; dx <= r; ++dx) {
          const int sx = cx + dx;
          if (sx < 0 || sx >= map_w) continue;
          failed += int(map.depth[size_t(sy) * map_w + sx]) < below;
        }
      }
      shadow[i] = float(failed) / taps;
    }
  });
}

}  // namespace campelo
