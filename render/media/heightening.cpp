#include "render/media/heightening.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/noise.h"
#include "render/sheet/paper_texture.h"

namespace campelo {
namespace {

// Salts of the per-seed random numbers.
enum Salt : uint32_t {
  kKeep = 0x1000,
  kBaryU = 0x2000,
  kBaryV = 0x3000,
  kDensity = 0x4000,
  kLength = 0x5000,
  kAngle = 0x6000,
  kBalance = 0x7000
};

uint32_t Mix(uint32_t face, uint32_t index, uint32_t salt, uint32_t seed) {
  return HashWords(face, index * 0x10001u + salt, seed);
}
float Unit(uint32_t face, uint32_t index, uint32_t salt, uint32_t seed) {
  return float(Mix(face, index, salt, seed) >> 8) * (1.0f / 16777216.0f);
}

}  // namespace

void HeighteningSeeds(const Mesh& mesh, const GBuffer& g, const Camera& camera, const Image& share,
                      const HeighteningStyle& style, uint32_t seed, float spacing_world,
                      std::vector<StrokeSeed>* out, SeedCandidates* kept) {
  out->clear();
  if (style.density <= 0 || !(spacing_world > 0)) return;
  const CameraFrame frame = camera.Frame();
  const float per_area = 1.0f / (spacing_world * spacing_world);
  SeedCandidates local_candidates;
  SeedCandidates& candidates = kept ? *kept : local_candidates;
  if (candidates.seed != seed || !(per_area <= candidates.per_area) ||
      !(candidates.per_area <= 2.0f * per_area)) {
    // Found for a density a half above this one, so that a closer view keeps them too.
    const float found_for = 1.5f * per_area;
    // Candidate k exists when k + 1 <= expected, or with the fractional remainder's
    // probability: a prefix of one fixed list, so a zoom keeps the earlier points. Where even
    // the largest face of its block would hold under one candidate, the first one's draw
    // decides most faces before their area is needed: Unit(face, 0) < most, tested on the
    // draw's 24 bits in one tight loop over the block (Unit is (bits >> 8) / 2^24, exact in a
    // float, so the test is bits >> 8 < ceil(most · 2^24)).
    const std::vector<float>& area_bounds = mesh.FaceAreaBounds();
    const size_t faces = mesh.triangles.size();
    constexpr size_t kBlocksPerChunk = 16;
    std::vector<std::vector<uint32_t>> parts((area_bounds.size() + kBlocksPerChunk - 1) /
                                             kBlocksPerChunk);
    tbb::parallel_for(size_t(0), parts.size(), [&](size_t part) {
      std::vector<uint32_t>& found = parts[part];
      for (size_t block = part * kBlocksPerChunk;
           block < std::min(area_bounds.size(), (part + 1) * kBlocksPerChunk); ++block) {
        const uint32_t begin = uint32_t(block * Mesh::kAreaBlock);
        const uint32_t end = uint32_t(std::min(faces, (block + 1) * Mesh::kAreaBlock));
        const float most = area_bounds[block] * found_for;
        if (most < 1.0f) {
          const uint32_t below = uint32_t(std::ceil(most * 16777216.0f));
          for (uint32_t face = begin; face < end; ++face)
            if ((Mix(face, 0, kKeep, seed) >> 8) < below) found.push_back(face);
        } else {
          for (uint32_t face = begin; face < end; ++face) found.push_back(face);
        }
      }
    });
    candidates.faces.clear();
    for (const auto& part : parts)
      candidates.faces.insert(candidates.faces.end(), part.begin(), part.end());
    candidates.seed = seed, candidates.per_area = found_for;
  }
  tbb::enumerable_thread_specific<std::vector<StrokeSeed>> local;
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, candidates.faces.size(), 1024),
      [&](const tbb::blocked_range<size_t>& range) {
        std::vector<StrokeSeed>& found = local.local();
        for (size_t c = range.begin(); c < range.end(); ++c) {
          const uint32_t face = candidates.faces[c];
          const size_t f = face;
          const float expected = mesh.FaceArea(f) * per_area;
          for (uint32_t k = 0; float(k) < expected; ++k) {
            if (float(k + 1) > expected && Unit(face, k, kKeep, seed) >= expected - float(k)) break;
            float u = Unit(face, k, kBaryU, seed), v = Unit(face, k, kBaryV, seed);
            if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
            const glm::uvec3& t = mesh.triangles[f];
            const glm::vec3 p = mesh.positions[t.x] +
                                u * (mesh.positions[t.y] - mesh.positions[t.x]) +
                                v * (mesh.positions[t.z] - mesh.positions[t.x]);
            const glm::vec3 q = frame.Project(p);
            if (!(q.z > 0) && !frame.ortho) continue;
            const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
            if (x < 0 || y < 0 || x >= g.width || y >= g.height) continue;
            const size_t i = g.Index(x, y);
            if (g.prim[i] == kNoFace) continue;
            // Visible: on the face the pixel sees, or within a couple of pixels of its depth.
            if (g.prim[i] != face && std::abs(g.depth[i] - q.z) > 2.0f * frame.PixelWorldSize(q.z))
              continue;
            const float s = share.pixels[i];
            // Density grows faster than the light: white gathers on the most lit planes.
            if (s <= 0.0f || Unit(face, k, kDensity, seed) >= style.density * s * s) continue;
            found.push_back({face, k, glm::vec2(q.x, q.y), s});
          }
        }
      });
  for (const auto& part : local) out->insert(out->end(), part.begin(), part.end());
  std::sort(out->begin(), out->end(), [](const StrokeSeed& a, const StrokeSeed& b) {
    return a.face != b.face ? a.face < b.face : a.index < b.index;
  });
}

void TraceHeighteningStrokes(const std::vector<StrokeSeed>& seeds, const GBuffer& g,
                             const Camera& camera, const Image& share, const Image& light,
                             const HeighteningStyle& style, uint32_t seed, float scale,
                             std::vector<Stroke>* out) {
  out->assign(seeds.size(), Stroke{});
  const CameraFrame frame = camera.Frame();
  const float hand_angle = glm::radians(style.hand_angle_deg);
  const glm::vec2 hand(std::cos(hand_angle), -std::sin(hand_angle));  // image y points down
  // The light's gradient that counts as a form (below it the hand's angle takes over): N·L
  // changing by 2 over a quarter of the image height.
  const float strong = 8.0f / float(camera.SheetHeight());
  // The field at a pixel: false off the figure.
  auto field = [&](int x, int y, glm::vec2* dir, glm::vec3* normal) {
    if (x < 1 || y < 1 || x >= g.width - 1 || y >= g.height - 1) return false;
    const size_t i = g.Index(x, y);
    if (g.prim[i] == kNoFace) return false;
    const float* p = &light.pixels[2 * i];
    const size_t row = 2 * size_t(g.width);
    const glm::vec2 gradient(0.5f * (p[2] - p[-2]), 0.5f * (p[row] - p[-row]));
    const float magnitude = glm::length(gradient);
    const glm::vec2 along =
        magnitude > 1e-9f ? glm::vec2(-gradient.y, gradient.x) / magnitude : hand;
    const glm::vec2 h = glm::dot(along, hand) < 0 ? -hand : hand;
    const glm::vec2 d = std::min(1.0f, magnitude / strong) * along + style.hand_bias * h;
    const float len = glm::length(d);
    *dir = len > 1e-5f ? d / len : hand;
    *normal = g.normal[i];
    return true;
  };
  tbb::parallel_for(size_t(0), seeds.size(), [&](size_t s) {
    const StrokeSeed& sd = seeds[s];
    const float jitter = glm::radians(style.angle_jitter_deg) *
                         (2.0f * Unit(sd.face, sd.index, kAngle, seed) - 1.0f);
    const float cj = std::cos(jitter), sj = std::sin(jitter);
    auto turn = [&](glm::vec2 d) { return glm::vec2(cj * d.x - sj * d.y, sj * d.x + cj * d.y); };
    const float length = style.length_px * scale * (0.55f + 0.45f * sd.share) *
                         (0.7f + 0.6f * Unit(sd.face, sd.index, kLength, seed));
    // The seed splits the length unevenly, so strokes do not all centre on their seeds.
    const float balance = 0.3f + 0.4f * Unit(sd.face, sd.index, kBalance, seed);
    glm::vec2 d0;
    glm::vec3 n0;
    if (!field(int(sd.pixel.x), int(sd.pixel.y), &d0, &n0)) return;
    d0 = turn(d0);
    const float depth0 = g.depth[g.Index(int(sd.pixel.x), int(sd.pixel.y))];
    const float step = 1.0f;
    std::vector<glm::vec2> halves[2];
    for (int side = 0; side < 2; ++side) {
      glm::vec2 p = sd.pixel, d = side ? -d0 : d0;
      const float reach = (side ? 1.0f - balance : balance) * length;
      float depth = depth0;
      for (float travelled = 0; travelled + step <= reach; travelled += step) {
        glm::vec2 nd;
        glm::vec3 n;
        const glm::vec2 next = p + step * d;
        if (!field(int(next.x), int(next.y), &nd, &n)) break;
        const size_t i = g.Index(int(next.x), int(next.y));
        // Stop where the surface folds away or jumps in depth, or the light fades.
        if (glm::dot(n, n0) < 0.6f) break;
        if (std::abs(g.depth[i] - depth) > 3.0f * frame.PixelWorldSize(depth)) break;
        if (share.pixels[i] < 0.3f * sd.share) break;
        nd = turn(nd);
        if (glm::dot(nd, d) < 0) nd = -nd;
        d = glm::normalize(d + 0.5f * (nd - d));  // follow the field, smoothly
        p = next, depth = g.depth[i];
        halves[side].push_back(p);
      }
    }
    Stroke& stroke = (*out)[s];
    stroke.points.assign(halves[1].rbegin(), halves[1].rend());
    stroke.points.push_back(sd.pixel);
    stroke.points.insert(stroke.points.end(), halves[0].begin(), halves[0].end());
    if (stroke.points.size() < 2) {  // a touch: one step either way
      stroke.points = {sd.pixel - 0.75f * d0, sd.pixel + 0.75f * d0};
    }
    std::vector<float> arc(stroke.points.size(), 0.0f);
    for (size_t k = 1; k < arc.size(); ++k)
      arc[k] = arc[k - 1] + glm::length(stroke.points[k] - stroke.points[k - 1]);
    const float width = std::max(style.width_px * scale, 0.35f) * (0.7f + 0.3f * sd.share);
    TaperWidths(arc, width, style.taper, &stroke.widths);
    stroke.opacity = style.opacity * (0.35f + 0.65f * sd.share);
  });
  out->erase(
      std::remove_if(out->begin(), out->end(), [](const Stroke& s) { return s.points.size() < 2; }),
      out->end());
}

float HighlightLineAt(const Image& smooth, const HeighteningStyle& style, float sigma_px, int x,
                      int y) {
  const size_t i = size_t(y) * smooth.width + x, row = 2 * size_t(smooth.width);
  const float* p = &smooth.pixels[2 * i];
  if (p[1] < 0.97f) return 0.0f;  // near the silhouette: a step, not a ridge
  const float c = p[0], lit = style.threshold;
  if (c < lit) return 0.0f;
  const float dxx = p[2] - 2 * c + p[-2], dyy = p[row] - 2 * c + p[-row];
  const float dxy = 0.25f * (p[row + 2] - p[row - 2] - p[-row + 2] + p[-row - 2]);
  const float lambda =
      0.5f * (dxx + dyy) - std::sqrt(0.25f * (dxx - dyy) * (dxx - dyy) + dxy * dxy);
  const float ridge = -lambda * (sigma_px * sigma_px);  // scale-normalised downward curvature
  return style.highlight_lines * Smoothstep(0.015f, 0.04f, ridge) *
         Smoothstep(lit, lit + style.softness, c);
}

HatchingStyle WhiteHatchingStyle(const HeighteningStyle& hs) {
  HatchingStyle w;
  w.density = hs.hatch;
  w.threshold = hs.hatch_threshold;
  w.softness = hs.hatch_softness;
  w.spacing_px = hs.hatch_spacing_px;
  w.length_px = hs.hatch_length_px;
  w.gap = 0.2f;
  w.width_px = hs.hatch_width_px;
  w.taper = 0.3f;
  w.opacity = hs.hatch_opacity;
  w.angle_deg = hs.hatch_angle_deg;
  w.cross = hs.hatch_cross;
  w.cross_angle_deg = hs.hatch_cross_angle_deg;
  w.wobble_px = 0.35f;
  w.restraint = 0.0f;
  w.patch_px = hs.hatch_patch_px;
  w.form = hs.hatch_form;
  w.patch_jitter_deg = hs.hatch_patch_jitter_deg;
  return w;
}

void LayWhiteHatching(const GBuffer& g, const Camera& camera, const Image& share,
                      const Camera& hatch_reference, const glm::vec3& origin, float pixel_world,
                      const Style& style, float scale, const HatchPatches* patches, Image* out) {
  if (style.heightening.hatch <= 0.0f) {
    *out = Image();
    return;
  }
  const HatchingStyle white = WhiteHatchingStyle(style.heightening);
  const HatchGeometry geometry =
      MakeHatchGeometry(white, hatch_reference, origin, pixel_world, patches);
  // Its own strokes: another seed than the pen's hatching, so the sets do not line up.
  LayHatching(g, camera, share, geometry, white, HatchRestraint{}, scale,
              uint32_t(style.paper.seed) ^ 0x5bd1e995u, out);
}

void LayHeightening(const HeighteningInputs& in, SeedCandidates* candidates,
                    const HeighteningScratch& scratch, const HeighteningOutputs& out) {
  const GBuffer& g = in.gbuffer;
  const Camera& camera = in.camera;
  const Image& share = in.share;
  const Style& style = in.style;
  const float scale = in.scale;
  const HeighteningStyle& hs = style.heightening;
  const uint32_t seed = uint32_t(style.paper.seed);
  Image* coverage = out.coverage;
  Image* shaded = out.shaded;
  coverage->Reset(g.width, g.height, 1, 0.0f);
  const float spacing_world = hs.spacing_px * scale * camera.PixelWorldSize(in.reference_depth);
  const float sigma = std::max(1.5f * scale, 0.7f);
  const Image& smooth_light = *scratch.smooth_light;
  BlurWithinFigure(g, in.light, sigma, scratch.smooth_light, scratch.spare);
  HeighteningSeeds(in.mesh, g, camera, share, hs, seed, spacing_world, scratch.seeds, candidates);
  TraceHeighteningStrokes(*scratch.seeds, g, camera, share, smooth_light, hs, seed, scale,
                          out.strokes);
  RasterizeStrokes(*out.strokes, coverage);
  const float grain_inv = 1.0f / std::max(style.paper.grain_scale_px * scale, 1e-3f);
  const float* white_hatching = in.white_hatching && !in.white_hatching->pixels.empty()
                                    ? in.white_hatching->pixels.data()
                                    : nullptr;
  const bool chalk = hs.medium == HeighteningMedium::kChalk;
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      // The white over the shading (LayWhite), where a stroke reaches past the figure too.
      auto lay_white = [&](float a) {
        if (shaded && a > 0.0f) shaded->SetRgb(x, y, glm::mix(shaded->Rgb(x, y), hs.color, a));
      };
      if (g.prim[i] == kNoFace) {
        lay_white(coverage->pixels[i]);
        continue;
      }
      const float s = share.pixels[i];
      // The body gathers on the very top of the light, where the white is laid thickest.
      const bool inner = x >= 1 && y >= 1 && x < g.width - 1 && y < g.height - 1;
      const float ridge =
          hs.highlight_lines > 0 && inner ? HighlightLineAt(smooth_light, hs, sigma, x, y) : 0.0f;
      float hatch = white_hatching ? white_hatching[i] : 0.0f;
      // The brush's white hatch drags over the tooth and breaks on its valleys.
      if (hatch > 0.0f && !chalk)
        hatch *= Smoothstep(-0.75f, 0.25f,
                            PaperTooth(float(x + camera.window_x), float(y + camera.window_y),
                                       grain_inv, seed, style.paper.fibre));
      float c = std::max({coverage->pixels[i], ridge, hs.body * s * s * s, hatch});
      // Chalk catches on the tooth's ridges and skips its valleys.
      if (chalk)
        c *= Smoothstep(-0.45f, 0.35f,
                        PaperTooth(float(x + camera.window_x), float(y + camera.window_y),
                                   grain_inv, seed, style.paper.fibre));
      coverage->pixels[i] = c;
      lay_white(c);
    }
  });
}

}  // namespace campelo
