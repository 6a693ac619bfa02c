// A stage of the frame (render/frame/renderer.cpp) for the media model: the bistre wash (paper
// §1.1.2: "a transparent warm wash laid over the toned paper"). The tone table's density is worked
// as watercolour is in Bousseau et al., "Interactive watercolor rendering with temporal coherence
// and abstraction" (NPAR 2006) and Montesdeoca et al., "Art-directed watercolor stylization of 3D
// animations" (2017): pigment gathers at the inner edge of each pass (edge darkening), varies at
// low frequency (pigment variation) and settles in the paper's tooth (granulation); then the
// pigment is multiplied over the paper, a subtractive transparent layer.
#pragma once

#include <campelo/style.h>

#include <algorithm>
#include <vector>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/sheet/paper_texture.h"

namespace campelo {

// A smooth quantity of the figure kept at 1/f of the image's resolution: means over the
// sheet's f × f blocks, blurred there, and read back bilinearly between the block centres.
class BlockField {
 public:
  BlockField() = default;
  // blocks: ceil((width + sx) / f) × ceil((height + sy) / f), the channels' means over the
  // blocks of an image width × height whose offset within its first block is (sx, sy).
  BlockField(const Image* blocks, int f, int sx, int sy, int width, int height);
  // Channel c at pixel (x, y) of the image.
  float At(int x, int y, int c) const {
    float value;
    AtChannels(x, y, c, 1, &value);
    return value;
  }
  // Channels first .. first + count - 1 at pixel (x, y) into out: bit for bit
  // blocks.BilinearChannels at ((x + sx + 0.5) / f − 0.5, (y + sy + 0.5) / f − 0.5), with that
  // read's clamped taps and weights found once per column and once per row, not per pixel.
  void AtChannels(int x, int y, int first, int count, float* out) const {
    const Taps &u = columns_[size_t(x)], &v = rows_[size_t(y)];
    const int w = blocks_->width, channels = blocks_->channels;
    const float* row0 = &blocks_->pixels[(size_t(v.lo) * w) * channels + first];
    const float* row1 = &blocks_->pixels[(size_t(v.hi) * w) * channels + first];
    const float *p00 = row0 + size_t(u.lo) * channels, *p10 = row0 + size_t(u.hi) * channels;
    const float *p01 = row1 + size_t(u.lo) * channels, *p11 = row1 + size_t(u.hi) * channels;
    BilinearBlend(p00, p10, p01, p11, u.t, v.t, count, out);
  }

 private:
  struct Taps {
    int lo, hi;  // the blocks either side along the axis
    float t;     // the weight of hi
  };
  const Image* blocks_ = nullptr;
  std::vector<Taps> columns_, rows_;  // per image column and row
};

// The softened cast shadow as it is made, read per pixel by the tone pass (At), so that the
// frame does not write it out and read it back. Its images live in the caller's buffers.
struct SoftShadowField {
  const Image* sharp = nullptr;    // not softened: the shadow itself
  const Image* blurred = nullptr;  // softened at full resolution: BlurWithinFigure's H×W×2
  BlockField blocks;               // else softened as blocks: (shadow × coverage, coverage)
  // The softened shadow in [0, 1] at a pixel of the figure.
  float At(const GBuffer& g, int x, int y) const {
    const size_t i = g.Index(x, y);
    if (sharp) return sharp->pixels[i];
    if (blurred) return std::clamp(blurred->pixels[2 * i], 0.0f, 1.0f);
    float means[2];
    blocks.AtChannels(x, y, 0, 2, means);
    return std::clamp(means[0] / std::max(means[1], 1e-3f), 0.0f, 1.0f);
  }
};

// Softens the cast-shadow edges: a Gaussian blur of sigma_px restricted to the figure
// (normalised by the blurred coverage, so the background does not lighten the rim). From
// sigma_px 2.5 the blur is taken at 1/f of the resolution, on blocks of the sheet's f × f grid
// (window: the image's place on the sheet, so tiles agree). shadow: H×W in [0, 1], zero off the
// figure (as FilteredShadow makes it), which the field may read (it must outlive it); the blur
// lives in scratch_a (scratch_b: reused).
SoftShadowField MakeSoftShadow(const GBuffer& gbuffer, const SheetWindow& window, float sigma_px,
                               const Image& shadow, Image* scratch_a, Image* scratch_b);
// The same, written out: out H×W, zero on the background.
void SoftenShadow(const GBuffer& gbuffer, const SheetWindow& window, float sigma_px,
                  const Image& shadow, Image* out, Image* scratch_a, Image* scratch_b);

// The pigment's own texture: H×W factors on the density, (1 + variation × low-frequency noise)
// × (1 − granulation × the paper's tooth). Fixed to the sheet (as the paper's texture is),
// seeded by paper.seed, and a function of the style and size only, so frames keep it.
// scale: image height over lines.reference_height_px.
void MakeWashTexture(const Style& style, float scale, int width, int height,
                     const SheetWindow& window, Image* out);

// What MakeWashTexture reads: frames keep the texture while it is equal (the wash's depth or
// colour, tuned live, do not rebuild it).
struct WashTextureKey {
  float pigment_variation = 0, granulation = 0, grain_scale_px = 0, fibre = 0, scale = 0;
  int seed = 0, width = 0, height = 0;
  SheetWindow window;
  WashTextureKey(const Style& style, float scale, int width, int height, const SheetWindow& window);
  bool operator==(const WashTextureKey&) const = default;
};

// density: H×W from ToneImage, in place: wash laid in the recesses whatever the light, after Luft,
// Colditz and Deussen, "Image enhancement by unsharp masking the depth buffer" (SIGGRAPH 2006).
// A pixel whose depth lies behind its neighbourhood's mean (sigma wash.cavity_radius_px × scale)
// by d takes wash.cavity × d / w more density, w the neighbourhood's width in world units, so a
// recess as deep as it is wide takes the full amount at any image size or distance. Within about
// 1.3 sigma of the figure's outer edge none is laid (a convex rim would read as a recess there),
// nor on a surface within about 1.5 sigma of passing behind another by more than 1.5 widths
// (Luft et al.'s halo: a sphere standing on a floor is no recess in the floor).
void LayCavityWash(const GBuffer& gbuffer, const Camera& camera, const Style& style, float scale,
                   Image* density, Image* scratch_a, Image* scratch_b);

// LayCavityWash in two steps, so that the tone pass can lay the cavity as it lays the tone: the
// neighbourhoods' means (in scratch_a, which the field reads; scratch_b: reused), then per pixel
// the share c of the remaining paper the cavity takes (density += (1 − density) × c).
class CavityField {
 public:
  CavityField(const GBuffer& gbuffer, const Camera& camera, const Style& style, float scale,
              Image* scratch_a, Image* scratch_b);
  bool empty() const { return cavity_ <= 0; }  // wash.cavity 0: none anywhere
  // c in [0, 1] at a pixel of the figure; 0 where none is laid.
  float At(const GBuffer& g, int x, int y) const;
  // How deep the recess at a pixel of the figure is, whatever wash.cavity: its depth behind the
  // neighbourhood over the neighbourhood's width (at most 1), faded out at the figure's edge and
  // in front of an occluder as At is; 0 on no recess. Made when wash.cavity or wash.accent is
  // set, else 0 everywhere.
  float Recess(const GBuffer& g, int x, int y) const;

 private:
  struct Parts {
    float inside = 0, open = 0, ratio = 0;  // ratio 0: no recess here
  };
  Parts PartsAt(const GBuffer& g, int x, int y) const;
  // The neighbourhood's width in world units at a view depth.
  float WidthAt(float depth) const {
    return std::max(2.0f * sigma_ * frame_.PixelWorldSize(depth), 1e-12f);
  }
  float cavity_ = 0, sigma_ = 0, occlusion_gain_ = 0;
  bool made_ = false;  // the means exist (wash.cavity or wash.accent)
  CameraFrame frame_{};
  BlockField means_;  // (depth × coverage, coverage, occluded)
};

// The wash pooling along the figure's contour in the shade (Bousseau, Kaplan, Thollot &
// Sillion, "Interactive watercolor rendering with temporal coherence and abstraction", NPAR
// 2006: pigment carried to the rim of the wet area dries darker there; applied at the figure's
// own edge, where the drawings' brush wash pools, rather than at each pass of the wash, which
// left a bright halo beside every pass edge). density: H×W from ToneImage, in place: d grows by
// wash.contour_pool × rim² × shade × d, rim 1 at the contour fading to 0 about 2σ inward (σ =
// wash.contour_pool_px × scale), shade the smoothstep of d from 0.45 to 0.75 (the lit side's
// envelope stays as it is, so the contour stays lost in the light). mask, blurred: scratch.
void PoolWashAtContour(const GBuffer& gbuffer, const Style& style, float scale, Image* density,
                       Image* mask, Image* blurred);

// density: H×W from ToneImage, in place: edge darkening, then the pigment texture.
// over_paper: when given, WashOverPaper of the worked density, made in the same pass.
void WorkWash(const GBuffer& gbuffer, const Style& style, float scale, const Image& texture,
              Image* density, Image* scratch, Image* over_paper = nullptr);

// The darkest darks: small brush accents of a deeper bistre in the deepest recesses (the eye's
// inner corner, the nostril, the line of the mouth, under the chin, the hair's gaps), as the
// drawings lay them below the wash and the line. shading: H×W×3 from WorkWash, in place, each
// pixel of the figure multiplied by mix(1, wash.accent_color, wash.accent × a), a the smoothstep
// of the recess (CavityField::Recess) from wash.accent_threshold over the next 0.3, less where
// the white is laid (heightening_share).
void LayDarkAccents(const GBuffer& gbuffer, const CavityField& cavity,
                    const Image& heightening_share, const Style& style, Image* shading);

// out: H×W×3, paper.color × (1 − density × (1 − wash.color)) on the figure, paper.background
// elsewhere.
void WashOverPaper(const GBuffer& gbuffer, const Image& density, const Style& style, Image* out);

}  // namespace campelo
