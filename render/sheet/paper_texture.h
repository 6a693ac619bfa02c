// The prepared sheet (paper §1.1.2: the toned paper is the drawing's middle value) as
// multiplicative RGB factors over the whole image, background included: the tooth (fine value
// noise, fibres along x), the mottle of a hand-prepared ground (low-frequency value noise), and
// optional ageing — the tone darkening toward the edges, and foxing (sparse soft brown spots).
// The manner of Bousseau et al. (NPAR 2006) and Montesdeoca et al. (2017): paper texture as a
// modulation of the whole sheet. Fixed to the sheet, not to the model (an orbit leaves the paper
// still), sized in pixels at the reference height so it scales with the resolution, and
// deterministic for paper.seed.
#pragma once

#include <campelo/style.h>

#include "core/image.h"
#include "core/noise.h"

namespace campelo {

// The tooth at pixel (x, y) in [-1, 1]: two octaves, a coarser one and a finer grain.
// grain_inv: 1 / (grain_scale_px × scale). fibre (paper.fibre): 1 stretches the coarse octave
// three to one along x (fibres, the first release's sheet, exactly), 0 leaves it round, as the
// tooth of the old sheets in ../shared/scans is an even speckle. The wash's granulation and the
// white's dry brush read the same field, so they settle in the sheet's own valleys.
inline float PaperTooth(float x, float y, float grain_inv, uint32_t seed, float fibre = 1.0f) {
  // At fibre 1 the factors are 0.5 and 1.5 exactly; at 0 both are their geometric mean.
  const float round = 1.0f - fibre;
  const float fx = 0.5f + 0.366f * round, fy = 1.5f - 0.634f * round;
  return 0.65f * ValueNoise(x * grain_inv * fx, y * grain_inv * fy, seed) +
         0.35f * ValueNoise(x * grain_inv * 2.0f + 17.0f, y * grain_inv * 2.0f, seed);
}

// Where an image lies on the sheet: its top-left pixel's sheet coordinates and the sheet's size
// (a tile of a large render). The default, 0 × 0, is an image that is the whole sheet.
struct SheetWindow {
  int x = 0, y = 0, sheet_width = 0, sheet_height = 0;
  bool operator==(const SheetWindow&) const = default;
};

// The tone an old sheet of this colour has faded to: paper.color moved by paper.age toward
// kAgedSheet, the warm grey every old blue sheet in ../shared/scans reads as (their blank paper's
// B − R is −0.13 to −0.08; a fresh blue sheet's +0.17).
inline constexpr glm::vec3 kAgedSheet{0.585f, 0.56f, 0.52f};
glm::vec3 AgedSheetColor(const PaperStyle& paper);
// The style a frame draws with: paper.color and paper.background aged (paper.age), age 0. The
// sheet fades; the media laid on it keep their own colours.
Style WithAgedSheet(const Style& style);

// False when every texture term is off (the texture would be all ones).
bool HasPaperTexture(const PaperStyle& paper);

// out: width × height factors, one channel, or three where foxing tints the sheet; empty when
// !HasPaperTexture. scale: image height over the reference height.
// window: where the image lies on the sheet (the texture is the sheet's, cut to the window).
void MakePaperTexture(const PaperStyle& paper, float scale, int width, int height,
                      const SheetWindow& window, Image* out);

}  // namespace campelo
