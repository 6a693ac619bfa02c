#include "render/frame/renderer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <cmath>

#include "core/error.h"
#include "core/timer.h"
#include "render/composite/composite.h"
#include "render/lines/image_lines.h"
#include "render/lines/pen_strokes.h"
#include "render/lines/suggestive_contours.h"
#include "render/media/hatching.h"
#include "render/media/heightening.h"
#include "render/media/shading.h"
#include "render/media/shadow_map.h"
#include "render/media/tone_table.h"
#include "render/media/wash.h"
#include "render/reference/reference_frame.h"
#include "render/sheet/paper_texture.h"

namespace campelo {
namespace {

using StageClock = Stopwatch;

}  // namespace

glm::vec3 LightToWorld(const Style& style, const Camera& reference) {
  return glm::normalize(reference.CameraToWorld(style.light.direction));
}

Renderer::Renderer(const Mesh& mesh)
    : mesh_(mesh), bounds_(mesh.Bounds()), scene_(mesh), feature_finder_(mesh) {}

FrameSetup Renderer::Setup(const Camera& camera, const glm::vec3& to_light, const Style& style,
                           const Camera* reference) const {
  // Sizes in the style are given at lines.reference_height_px of the whole sheet; a window of
  // it draws at the sheet's scale, with its textures at the sheet's coordinates.
  const int sheet_h = camera.SheetHeight();
  return FrameSetup{
      .camera = camera,
      .to_light = to_light,
      .style = style,
      .reference = reference,
      .width = camera.width,
      .height = camera.height,
      .window = SheetWindow{camera.window_x, camera.window_y, camera.SheetWidth(), sheet_h},
      .scale = float(sheet_h) / style.lines.reference_height_px,
      .reference_depth = std::max(camera.Frame().Project(bounds_.Center()).z, 1e-6f),
      .media = style.shading.model == ShadingModel::kMedia,
  };
}

const RenderPasses& Renderer::Render(const Camera& camera, const glm::vec3& to_light,
                                     const Style& style, const Camera* reference) {
  Render(camera, to_light, style, reference, &passes_);
  return passes_;
}

void Renderer::Render(const Camera& camera, const glm::vec3& to_light, const Style& given,
                      const Camera* reference, RenderPasses* passes) {
  if (reference_)
    return reference::RenderFrame(mesh_, scene_, camera, to_light, given, reference, passes);
  const Style style = WithAgedSheet(given);
  StageTimings& t = passes->timings;
  t = StageTimings{};
  StageClock total, clock;
  const FrameSetup f = Setup(camera, to_light, style, reference);

  // N·L, read by the media and by the pen's light rule alike, is made with the G-buffer.
  const bool light_needed = f.media || (style.lines.enabled && style.pen.enabled);
  if (light_needed)
    RenderGBuffer(scene_, mesh_, camera, style.shading.smooth_angle_deg, &passes->gbuffer, to_light,
                  &buffers_.light);
  else
    RenderGBuffer(scene_, mesh_, camera, style.shading.smooth_angle_deg, &passes->gbuffer);
  t.gbuffer_ms = clock.LapMs();

  // The shade (shadow, wash, white, hatching) and the lines depend only on the G-buffer and the
  // light, so they run side by side: each stage is parallel within itself, and the lines'
  // serial steps (chaining, the strokes' density) fill the other core. Each branch writes its
  // own passes and uses its own scratch (FrameBuffers).
  {
    tbb::task_group side_by_side;
    side_by_side.run([&] { DrawLines(f, passes); });
    try {
      Shade(f, passes);
    } catch (...) {
      side_by_side.wait();  // the lines still use the G-buffer: let them end first
      throw;
    }
    side_by_side.wait();  // rethrows the lines' exception, if any
  }
  clock.LapMs();
  Composite(f, passes);
  t.composite_ms = clock.LapMs();
  t.total_ms = total.LapMs();
}

void Renderer::Shade(const FrameSetup& f, RenderPasses* passes) {
  StageTimings& t = passes->timings;
  const GBuffer& g = passes->gbuffer;
  StageClock clock;
  passes->shadow.Resize(f.width, f.height, 1);
  if (f.style.shadows.enabled) {
    // Made for the whole sheet: every window of it shares one map.
    const ShadowMapKey key{f.to_light, f.camera.SheetWidth(), f.camera.SheetHeight(),
                           f.style.shadows.map_scale};
    const ShadowMap& map = cache_.shadow_map.For(key, [&](ShadowMap* out) {
      BuildShadowMap(scene_, bounds_, f.to_light, key.sheet_width, key.sheet_height,
                     f.style.shadows, out);
    });
    t.shadow_map_ms = clock.LapMs();
    FilteredShadow(g, map, f.style.shadows, &passes->shadow.pixels);
    t.pcf_ms = clock.LapMs();
  } else {
    passes->shadow.Reset(f.width, f.height, 1, 0.0f);
  }
  if (f.media) return ShadeWithMedia(f, passes);
  ShadeImage(g, f.camera, f.to_light, f.style, &passes->shading);
  ApplyShadows(g, passes->shadow.pixels, f.style, &passes->shading);
  for (Image* unused :
       {&passes->wash, &passes->heightening_share, &passes->heightening, &passes->hatching})
    *unused = Image();
  passes->heightening_strokes.clear();
  t.shading_ms = clock.LapMs();
}

void Renderer::ShadeWithMedia(const FrameSetup& f, RenderPasses* passes) {
  StageTimings& t = passes->timings;
  const GBuffer& g = passes->gbuffer;
  const Style& style = f.style;
  FrameBuffers& b = buffers_;
  StageClock clock;
  // The softened shadow and the recesses' neighbourhoods are read per pixel as the tone is
  // laid: one pass over the figure for the three.
  const SoftShadowField soft_shadow =
      MakeSoftShadow(g, f.window, style.wash.shadow_soften_px * f.scale, passes->shadow,
                     &b.soft_shadow_blocks, &b.block_spare);
  const CavityField cavity(g, f.camera, style, f.scale, &b.cavity_means, &b.block_spare);
  ToneImage(g, b.light, soft_shadow, ToneTable(style), &cavity, &passes->wash,
            &passes->heightening_share);
  const Image& texture = cache_.wash_texture.For(
      WashTextureKey(style, f.scale, f.width, f.height, f.window),
      [&](Image* out) { MakeWashTexture(style, f.scale, f.width, f.height, f.window, out); });
  // The heightening's blur buffers are free until it runs.
  PoolWashAtContour(g, style, f.scale, &passes->wash, &b.blurred, &b.blur_spare);
  WorkWash(g, style, f.scale, texture, &passes->wash, &b.blurred, &passes->shading);
  LayDarkAccents(g, cavity, passes->heightening_share, style, &passes->shading);
  t.shading_ms = clock.LapMs();
  const float pixel_world = f.scale * f.camera.PixelWorldSize(f.reference_depth);
  const Camera& hatch_reference = f.reference ? *f.reference : f.camera;
  const uint32_t seed = uint32_t(style.paper.seed);
  auto patches_for = [&](float cell, Cached<HatchPatches, HatchPatchKey>* slot) {
    return &slot->For({cell, seed}, [&](HatchPatches* out) {
      BuildHatchPatches(mesh_, cell, bounds_.Center(), seed, out);
    });
  };
  const float white_cell = HatchPatchCell(WhiteHatchingStyle(style.heightening), pixel_world);
  const float pen_cell = HatchPatchCell(style.hatching, pixel_world);
  const HatchPatches* white_patches = patches_for(white_cell, &cache_.white_hatch_patches);
  // The pen and the white share one partition when their patches are of a size.
  const HatchPatches* pen_patches =
      pen_cell == white_cell ? white_patches : patches_for(pen_cell, &cache_.pen_hatch_patches);
  LayWhiteHatching(g, f.camera, passes->heightening_share, hatch_reference, bounds_.Center(),
                   pixel_world, style, f.scale, white_patches, &b.white_hatching);
  LayHeightening({mesh_, g, f.camera, passes->heightening_share, b.light, style, f.scale,
                  f.reference_depth, &b.white_hatching},
                 &cache_.heightening_candidates, {&b.heightening_seeds, &b.blurred, &b.blur_spare},
                 {&passes->heightening_strokes, &passes->heightening, &passes->shading});
  t.heightening_ms = clock.LapMs();
  const HatchGeometry hatch = MakeHatchGeometry(style.hatching, hatch_reference, bounds_.Center(),
                                                pixel_world, pen_patches);
  LayHatching(g, f.camera, passes->wash, hatch, style.hatching, HatchRestraintFor(style), f.scale,
              seed, &passes->hatching);
  t.hatching_ms = clock.LapMs();
}

void Renderer::DrawLines(const FrameSetup& f, RenderPasses* passes) {
  StageTimings& t = passes->timings;
  const GBuffer& g = passes->gbuffer;
  const Style& style = f.style;
  FrameBuffers& b = buffers_;
  passes->visible_lines.segments.clear();
  passes->pen_strokes.Clear();
  if (!style.lines.enabled) {
    passes->geometry_coverage.Reset(f.width, f.height, 1, 0.0f);
    passes->normal_depth_strength.Reset(f.width, f.height, 1, 0.0f);
    return;
  }
  StageClock clock;
  feature_finder_.Find(f.camera, style.lines, &b.features);
  passes->visible_lines = VisibleSegments(mesh_, b.features, f.camera, g, style.lines);
  const double find_ms = clock.LapMs();
  const int step = std::max(1, int(std::lround(f.scale)));
  NormalDepthLines(g, f.camera, glm::length(bounds_.Extent()), style.lines, step,
                   &passes->normal_depth_strength);
  SuggestiveContours(g, f.camera, style.lines, f.scale, &passes->normal_depth_strength,
                     &b.line_scratch_a, &b.line_scratch_b);
  if (style.pen.enabled)
    WeighImageLinesByLight(style.pen, g, b.light, &passes->normal_depth_strength);
  t.image_lines_ms = clock.LapMs();
  if (!style.pen.enabled) {
    RasterizeLines(passes->visible_lines, f.width, f.height,
                   ScaledLineWidth(style.lines, f.camera.SheetHeight()),
                   &passes->geometry_coverage);
  } else {
    BuildPenStrokes(ChainSegments(passes->visible_lines), g, b.light, f.camera, style, f.scale,
                    f.reference_depth, &passes->pen_strokes);
    ControlLineDensity(style.pen, f.scale, g, &passes->pen_strokes, &passes->normal_depth_strength,
                       &b.line_scratch_a, &b.line_scratch_b);
    passes->geometry_coverage.Reset(f.width, f.height, 1, 0.0f);
    RasterizeStrokes(passes->pen_strokes.strokes, &passes->geometry_coverage);
  }
  t.object_lines_ms = find_ms + clock.LapMs();
}

void Renderer::Composite(const FrameSetup& f, RenderPasses* passes) {
  const Style& style = f.style;
  LineStyle composite = style.lines;
  if (style.pen.enabled) composite.geometry_weight = style.pen.ink;
  // Darkened by the hatching in the same pass, where there is one (the media model's).
  const bool hatched = passes->hatching.pixels.size() == passes->geometry_coverage.pixels.size();
  CompositeLines(passes->geometry_coverage, passes->normal_depth_strength, composite,
                 &buffers_.blurred, &buffers_.blur_spare, &passes->lines,
                 hatched ? &passes->hatching : nullptr);
  // The sheet's texture depends only on the paper keys and the size (the scale follows from
  // the height and lines.reference_height_px): kept between frames, copied into the pass.
  passes->paper = cache_.paper_texture.For(
      PaperTextureKey{style.paper, f.scale, f.width, f.height, f.window}, [&](Image* out) {
        MakePaperTexture(style.paper, f.scale, f.width, f.height, f.window, out);
      });
  DarkenByLines(passes->shading, passes->lines, passes->paper, style.lines, &passes->final_image);
}

Image LineTone(const Image& strength) {
  Image out = strength;
  for (float& v : out.pixels) v = 1.0f - v;
  return out;
}

Image CoverageMask(const GBuffer& g) {
  Image mask(g.width, g.height, 1);
  for (size_t i = 0; i < mask.pixels.size(); ++i) mask.pixels[i] = g.prim[i] != kNoFace;
  return mask;
}

}  // namespace campelo

namespace campelo {

const RenderPasses& Renderer::Render(const View& view, const Style& style) {
  const Camera camera = view.CameraFor(bounds_);
  const Camera reference = view.LightReferenceFor(bounds_);
  return Render(camera, LightToWorld(style, reference), style, &reference);
}

}  // namespace campelo
