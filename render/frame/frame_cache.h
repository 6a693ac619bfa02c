// What one frame keeps for the next (paper §3.1's pipeline, run many times by `tune`, orbits and
// tiles): each product with the value it was made for. A product is rebuilt exactly when its
// key differs (`operator==` over every input it reads), so a missed input is a missing key field
// here, in one list, and Invalidate() forgets them all.
//
//   product                 made by            key
//   shadow map              BuildShadowMap     light direction, sheet size, shadows.map_scale
//   wash pigment texture    MakeWashTexture    WashTextureKey (the wash's texture keys, size)
//   sheet texture           MakePaperTexture   the paper keys, scale, size, window
//   heightening candidates  HeighteningSeeds   their seed and density window (SeedCandidates)
//   crease edges            FeatureEdgeFinder  lines.crease_angle_deg (the mesh is fixed)
//   hatch patches (pen,     BuildHatchPatches  their cell side and seed (the mesh is fixed)
//     white)
//
// The candidates' key is their stage's own rule (a density window, not equality); the crease
// edges live in the finder, bound to the mesh, which keeps them by their one key.
#pragma once

#include <campelo/style.h>

#include <glm/glm.hpp>
#include <optional>

#include "core/image.h"
#include "render/media/hatch_patches.h"
#include "render/media/heightening.h"
#include "render/media/shadow_map.h"
#include "render/media/wash.h"
#include "render/sheet/paper_texture.h"

namespace campelo {

// A product and the key it was made for; the buffer is kept when the key is forgotten.
template <class Product, class Key>
class Cached {
 public:
  // The product for `key`: `make(&product)` runs when the key differs from the last one.
  template <class Make>
  const Product& For(const Key& key, Make&& make) {
    if (!key_ || !(*key_ == key)) {
      make(&product_);
      key_ = key;
    }
    return product_;
  }
  void Invalidate() { key_.reset(); }

 private:
  std::optional<Key> key_;
  Product product_;
};

struct ShadowMapKey {
  glm::vec3 to_light{0.0f};
  int sheet_width = 0, sheet_height = 0;
  float map_scale = 0;
  bool operator==(const ShadowMapKey&) const = default;
};

struct PaperTextureKey {
  PaperStyle paper;
  float scale = 0;
  int width = 0, height = 0;
  SheetWindow window;
  bool operator==(const PaperTextureKey&) const = default;
};

struct HatchPatchKey {
  float cell_world = 0;
  uint32_t seed = 0;
  bool operator==(const HatchPatchKey&) const = default;
};

struct FrameCache {
  Cached<ShadowMap, ShadowMapKey> shadow_map;
  Cached<Image, WashTextureKey> wash_texture;
  Cached<Image, PaperTextureKey> paper_texture;
  SeedCandidates heightening_candidates;
  Cached<HatchPatches, HatchPatchKey> pen_hatch_patches, white_hatch_patches;
  // Forgets every product: the next frame makes each afresh.
  void Invalidate() {
    shadow_map.Invalidate();
    wash_texture.Invalidate();
    paper_texture.Invalidate();
    heightening_candidates = SeedCandidates{};
    pen_hatch_patches.Invalidate();
    white_hatch_patches.Invalidate();
  }
};

}  // namespace campelo
