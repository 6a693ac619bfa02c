#include "render/lines/pen_strokes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/noise.h"

namespace campelo {
namespace {

// An endpoint quantised to 1/100 pixel, with its line kind: ends that meet share a key.
struct PointKey {
  int kind;
  long long x, y;
  auto operator<=>(const PointKey&) const = default;
};

PointKey Key(LineKind kind, const glm::vec2& p) {
  return {int(kind), std::llround(p.x * 100.0), std::llround(p.y * 100.0)};
}

struct KeyedEnd {
  PointKey key;
  uint32_t segment;
};

}  // namespace

std::vector<Polyline> ChainSegments(const LineSet& lines) {
  const auto& segs = lines.segments;
  // A sorted table of the ends rather than a std::multimap: one allocation instead of one per
  // end (the map was 4 ms a frame at 1M triangles). The stable sort keeps the segments of one
  // end in index order, the order the map's equal_range gave.
  std::vector<KeyedEnd> ends;
  ends.reserve(2 * segs.size());
  for (size_t i = 0; i < segs.size(); ++i) {
    ends.push_back({Key(segs[i].kind, segs[i].a), uint32_t(i)});
    ends.push_back({Key(segs[i].kind, segs[i].b), uint32_t(i)});
  }
  std::stable_sort(ends.begin(), ends.end(),
                   [](const KeyedEnd& l, const KeyedEnd& r) { return l.key < r.key; });
  std::vector<bool> used(segs.size(), false);
  auto take_next = [&](LineKind kind, const glm::vec2& at, glm::vec2* other) {
    const PointKey key = Key(kind, at);
    auto it = std::lower_bound(ends.begin(), ends.end(), key,
                               [](const KeyedEnd& e, const PointKey& k) { return e.key < k; });
    for (; it != ends.end() && it->key == key; ++it) {
      if (used[it->segment]) continue;
      used[it->segment] = true;
      const LineSegment& s = segs[it->segment];
      *other = Key(kind, s.a) == key ? s.b : s.a;
      return true;
    }
    return false;
  };
  std::vector<Polyline> polylines;
  for (size_t i = 0; i < segs.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    Polyline line{segs[i].kind, {segs[i].a, segs[i].b}};
    glm::vec2 next;
    while (take_next(line.kind, line.points.back(), &next)) line.points.push_back(next);
    std::vector<glm::vec2> head;
    glm::vec2 front = line.points.front();
    while (take_next(line.kind, front, &next)) head.push_back(front = next);
    line.points.insert(line.points.begin(), head.rbegin(), head.rend());
    polylines.push_back(std::move(line));
  }
  return polylines;
}

namespace {

// Smooth 3-D value noise in [-1, 1] (the waver fixed to the surface).
float ValueNoise3(const glm::vec3& p, uint32_t seed) {
  const glm::vec3 f = glm::floor(p);
  const glm::vec3 t = p - f;
  const glm::vec3 s = t * t * (3.0f - 2.0f * t);
  const int x = int(f.x), y = int(f.y), z = int(f.z);
  auto h = [&](int i, int j, int k) {
    return LatticeHash(x + i, y + j, seed + uint32_t(z + k) * 0x9e3779b1u);
  };
  auto lerp = [](float a, float b, float u) { return a + u * (b - a); };
  const float a = lerp(lerp(h(0, 0, 0), h(1, 0, 0), s.x), lerp(h(0, 1, 0), h(1, 1, 0), s.x), s.y);
  const float b = lerp(lerp(h(0, 0, 1), h(1, 0, 1), s.x), lerp(h(0, 1, 1), h(1, 1, 1), s.x), s.y);
  return lerp(a, b, s.z);
}

// The chain resampled every pixel along its length.
std::vector<glm::vec2> Resample(const std::vector<glm::vec2>& points) {
  std::vector<glm::vec2> out;
  if (points.empty()) return out;
  out.push_back(points[0]);
  float carried = 0.0f;
  for (size_t i = 1; i < points.size(); ++i) {
    const glm::vec2 a = points[i - 1], b = points[i];
    const float len = glm::length(b - a);
    float t = 1.0f - carried;
    while (t <= len) {
      out.push_back(a + (b - a) * (t / len));
      t += 1.0f;
    }
    carried = len - (t - 1.0f);
  }
  if (glm::length(out.back() - points.back()) > 0.25f) out.push_back(points.back());
  return out;
}

}  // namespace

float InkWeight(const PenStyle& pen, float n_dot_l) {
  return pen.shade_weight +
         (pen.light_weight - pen.shade_weight) * Smoothstep(0.0f, pen.lost_light, n_dot_l);
}

void WeighImageLinesByLight(const PenStyle& pen, const GBuffer& g, const Image& light,
                            Image* strength) {
  const int w = g.width;
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < w; ++x) {
      float& v = strength->pixels[size_t(y) * w + x];
      if (v <= 0.0f) continue;
      float l = 0.0f;
      glm::vec3 p;
      const size_t i = g.Index(x, y);
      if (g.prim[i] != kNoFace)
        v = std::min(1.0f, v * InkWeight(pen, light.pixels[i]));
      else if (SurfaceNear(g, light, glm::vec2(x + 0.5f, y + 0.5f), &l, &p))
        v = std::min(1.0f, v * InkWeight(pen, l));
    }
  });
}

bool SurfaceNear(const GBuffer& g, const Image& light, glm::vec2 p, float* n_dot_l,
                 glm::vec3* position) {
  const int cx = int(std::floor(p.x)), cy = int(std::floor(p.y));
  float sum = 0.0f, best = 1e30f;
  int count = 0, best_x = 0, best_y = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = cx + dx, y = cy + dy;
      if (x < 0 || y < 0 || x >= g.width || y >= g.height) continue;
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) continue;
      sum += light.pixels[i], ++count;
      const float d = float(dx * dx + dy * dy);
      if (d < best) best = d, best_x = x, best_y = y;
    }
  if (!count) return false;
  *n_dot_l = sum / float(count);
  *position = g.Position(best_x, best_y);  // the first nearest, once
  return true;
}

void BuildPenStrokes(const std::vector<Polyline>& chains, const GBuffer& g, const Image& light,
                     const Camera& camera, const Style& style, float scale, float reference_depth,
                     PenStrokes* out) {
  out->Clear();
  const PenStyle& pen = style.pen;
  const uint32_t seed = uint32_t(style.paper.seed);
  const float width = style.lines.width_px * pen.width_scale * scale;
  const float wavelength_world =
      std::max(pen.wobble_scale_px * scale, 1.0f) * camera.PixelWorldSize(reference_depth);
  const float cos_split = std::cos(glm::radians(pen.split_angle_deg));
  std::vector<std::vector<Stroke>> per_chain(chains.size());
  tbb::parallel_for(size_t(0), chains.size(), [&](size_t c) {
    const std::vector<glm::vec2> points = Resample(chains[c].points);
    const size_t n = points.size();
    if (n < 2) return;
    // Light, position and direction at every point.
    std::vector<float> weight(n, pen.shade_weight);
    std::vector<glm::vec3> world(n, glm::vec3(0.0f));
    bool any = false;
    for (size_t i = 0; i < n; ++i) {
      float l = 0.0f;
      if (SurfaceNear(g, light, points[i], &l, &world[i])) {
        weight[i] = InkWeight(pen, l), any = true;
      } else if (i > 0) {
        weight[i] = weight[i - 1], world[i] = world[i - 1];
      }
    }
    if (!any) return;
    // Smoothed along the chain, so a line fades rather than flickers.
    std::vector<float> smooth(n);
    for (size_t i = 0; i < n; ++i) {
      float sum = 0.0f;
      int count = 0;
      for (size_t j = i >= 3 ? i - 3 : 0; j <= std::min(n - 1, i + 3); ++j)
        sum += weight[j], ++count;
      smooth[i] = sum / float(count);
    }
    auto direction = [&](size_t i) {
      const glm::vec2 d = points[std::min(n - 1, i + 2)] - points[i >= 2 ? i - 2 : 0];
      const float len = glm::length(d);
      return len > 1e-6f ? d / len : glm::vec2(1.0f, 0.0f);
    };
    // Split: lost in the light, sharp turns, a jittered maximum length.
    std::vector<std::pair<size_t, size_t>> pieces;
    size_t start = n;
    float limit = 0.0f;
    for (size_t i = 0; i < n; ++i) {
      const bool lost = smooth[i] < 0.25f * std::max(pen.shade_weight, 0.25f);
      if (start == n) {
        if (lost) continue;
        start = i;
        const float jitter = 0.5f * (ValueNoise3(world[i] / wavelength_world, seed + 71) + 1.0f);
        limit = pen.max_length_px * scale * (0.65f + 0.7f * jitter);
        continue;
      }
      const bool turn =
          i + 2 < n && i >= 2 && glm::dot(direction(i - 2), direction(i + 2)) < cos_split;
      const bool too_long = float(i - start) >= limit;
      if (lost || turn || too_long || i + 1 == n) {
        const size_t end = (lost ? i - 1 : i);
        if (end > start) pieces.emplace_back(start, end);
        start = lost ? n : i;
        if (!lost) {
          const float jitter = 0.5f * (ValueNoise3(world[i] / wavelength_world, seed + 71) + 1.0f);
          limit = pen.max_length_px * scale * (0.65f + 0.7f * jitter);
        }
      }
    }
    for (const auto& [a, b] : pieces) {
      Stroke s;
      std::vector<float> arc;
      for (size_t i = a; i <= b; ++i) {
        glm::vec2 p = points[i];
        if (pen.wobble_px > 0) {
          const glm::vec2 d = direction(i);
          p += glm::vec2(-d.y, d.x) * (pen.wobble_px * scale) *
               ValueNoise3(world[i] / wavelength_world, seed + 17);
        }
        arc.push_back(s.points.empty() ? 0.0f : arc.back() + glm::length(p - s.points.back()));
        s.points.push_back(p);
      }
      TaperWidths(arc, width, pen.taper, &s.widths);
      for (size_t k = 0; k < s.widths.size(); ++k)
        s.widths[k] *= std::clamp(0.25f + 0.75f * smooth[a + k], 0.0f, 2.0f);
      s.opacity = 1.0f;
      per_chain[c].push_back(std::move(s));
    }
  });
  for (size_t c = 0; c < chains.size(); ++c)
    for (Stroke& s : per_chain[c]) {
      out->strokes.push_back(std::move(s));
      out->kinds.push_back(chains[c].kind);
    }
}

bool IsExteriorContour(const Stroke& stroke, const GBuffer& g) {
  auto background = [&](glm::vec2 p) {
    const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
    return x < 0 || y < 0 || x >= g.width || y >= g.height || g.prim[g.Index(x, y)] == kNoFace;
  };
  const size_t n = stroke.points.size();
  size_t outer = 0;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec2 d = stroke.points[std::min(n - 1, i + 1)] - stroke.points[i > 0 ? i - 1 : 0];
    const float len = glm::length(d);
    const glm::vec2 normal = len > 1e-6f ? glm::vec2(-d.y, d.x) / len : glm::vec2(0.0f, 1.0f);
    outer += background(stroke.points[i] + 2.5f * normal) ||
             background(stroke.points[i] - 2.5f * normal);
  }
  return 2 * outer >= n;
}

void ControlLineDensity(const PenStyle& pen, float scale, const GBuffer& g, PenStrokes* strokes,
                        Image* normal_depth, Image* a, Image* b) {
  if (pen.density_target <= 0) return;
  std::vector<uint8_t> exterior(strokes->strokes.size());
  tbb::parallel_for(size_t(0), exterior.size(),
                    [&](size_t s) { exterior[s] = IsExteriorContour(strokes->strokes[s], g); });
  const int w = normal_depth->width, h = normal_depth->height;
  // b, first: the lines' ink — each stroke point splats its width into its pixel, the
  // normal-depth lines add their strength. a: its mean over a 13 × 13 px window (at the
  // reference height): a box, because a density measure is a count in a window (Grabli et al.)
  // and OpenCV's box filter costs the same at any size. Then b: pixels within 3 px of the
  // exterior contour, where the normal-depth lines are never weakened.
  b->Reset(w, h, 1, 0.0f);
  for (size_t s = 0; s < strokes->strokes.size(); ++s) {
    const Stroke& stroke = strokes->strokes[s];
    for (size_t k = 0; k < stroke.points.size(); ++k) {
      const int x = int(stroke.points[k].x), y = int(stroke.points[k].y);
      if (x < 0 || y < 0 || x >= w || y >= h) continue;
      b->pixels[size_t(y) * w + x] += stroke.widths[k] * stroke.opacity;
    }
  }
  tbb::parallel_for(size_t(0), b->pixels.size(),
                    [&](size_t i) { b->pixels[i] += normal_depth->pixels[i]; });
  BoxMean(*b, 2 * std::max(1, int(std::lround(6.0f * scale))) + 1, a);
  // The contour's neighbourhood stamped as squares around its points: the same set as a
  // dilation of the points by a (2r + 1)² rectangle, at the cost of the contour alone.
  b->Reset(w, h, 1, 0.0f);
  const int r = std::max(1, int(std::lround(3.0f * scale)));
  for (size_t s = 0; s < strokes->strokes.size(); ++s) {
    if (!exterior[s]) continue;
    for (const glm::vec2& point : strokes->strokes[s].points) {
      const int x = int(point.x), y = int(point.y);
      if (x < 0 || y < 0 || x >= w || y >= h) continue;
      for (int sy = std::max(0, y - r); sy <= std::min(h - 1, y + r); ++sy)
        std::fill_n(&b->pixels[size_t(sy) * w + std::max(0, x - r)],
                    std::min(w - 1, x + r) - std::max(0, x - r) + 1, 1.0f);
    }
  }
  const Image& contour_coverage = *b;
  const Image& density = *a;
  auto density_at = [&](glm::vec2 p) {
    const int x = std::clamp(int(p.x), 0, w - 1), y = std::clamp(int(p.y), 0, h - 1);
    return density.pixels[size_t(y) * w + x];
  };
  // The kept strokes compacted in place, in their order.
  size_t kept = 0;
  for (size_t s = 0; s < strokes->strokes.size(); ++s) {
    Stroke& stroke = strokes->strokes[s];
    if (!exterior[s]) {
      float mean = 0.0f, length = 0.0f;
      for (size_t k = 0; k < stroke.points.size(); ++k) {
        mean += density_at(stroke.points[k]);
        if (k) length += glm::length(stroke.points[k] - stroke.points[k - 1]);
      }
      mean /= float(stroke.points.size());
      if (mean > pen.density_target) {
        if (length < pen.min_length_px * scale) continue;
        const float thin = std::clamp(pen.density_target / mean, 0.35f, 1.0f);
        for (float& width : stroke.widths) width *= thin;
      }
    }
    if (kept != s) {
      strokes->strokes[kept] = std::move(stroke);
      strokes->kinds[kept] = strokes->kinds[s];
    }
    ++kept;
  }
  strokes->strokes.resize(kept);
  strokes->kinds.resize(kept);
  // The normal-depth lines where crowded, away from the contour.
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      float& v = normal_depth->pixels[i];
      if (v <= 0.0f || contour_coverage.pixels[i] > 0.05f) continue;
      const float d = density.pixels[i];
      if (d > pen.density_target) v *= std::clamp(pen.density_target / d, 0.3f, 1.0f);
    }
  });
}

}  // namespace campelo
