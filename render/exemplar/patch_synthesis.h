// Guided patch synthesis: the target is made of the source's patches, each chosen where the two
// images' guides agree and the source's marks fit the target's neighbours. Multi-scale
// PatchMatch (Barnes et al., SIGGRAPH 2009) over the energy of Image Analogies (Hertzmann et
// al., SIGGRAPH 2001: guide and style terms in one patch distance) and StyLit (Fišer et al.,
// SIGGRAPH 2016), with an occupancy penalty that spreads the target over the whole source
// (Kaspar et al., "Self tuning texture optimization", 2015; the uniformity weight of Ebsynth)
// instead of repeating the source's few best patches, and voting (Wexler et al. 2007) between
// iterations.
//
// Both images are feature images of kFeatureChannels floats a pixel: channels [0, 3) the style
// (the marks: RGB), the rest the guides (five scalar guides and a two-channel orientation), every
// channel already multiplied by the square root of its weight so that the patch distance is a
// plain sum of squares. The orientation takes three channels: (c·cos 2θ, c·sin 2θ) on both sides
// (c the coherence) and, on the source's only, √(f² − c²) with f its figure guide (the
// target's is 0). Inside the source's figure the two then sum to one whatever the coherence, so
// the term is −2·c_s·c_t·cos 2Δθ plus constants: aligned strokes are preferred as strongly as
// the target is sure of its direction, and where it has none (a flat, strokeless part of a
// render) hatched and directionless patches cost alike. The target's style
// channels are unknown; the synthesis writes them.
//
// Deterministic for a seed whatever the thread count: rows are processed in a fixed number of
// stripes, each reading the other stripes' field and the source's occupancy as they were when
// the iteration began.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace campelo {

inline constexpr int kFeatureChannels = 11;
inline constexpr int kStyleChannels = 3;

struct FeatureImage {
  int width = 0, height = 0;
  std::vector<float> data;  // width × height × kFeatureChannels
  FeatureImage() = default;
  FeatureImage(int w, int h) : width(w), height(h), data(size_t(w) * h * kFeatureChannels, 0) {}
  float* At(int x, int y) { return &data[(size_t(y) * width + x) * kFeatureChannels]; }
  const float* At(int x, int y) const { return &data[(size_t(y) * width + x) * kFeatureChannels]; }
};

// Where each target pixel's patch comes from: the source pixel its centre maps to.
struct NearestField {
  int width = 0, height = 0;
  std::vector<int32_t> x, y;
  void Reset(int w, int h) {
    width = w, height = h;
    x.assign(size_t(w) * h, 0), y.assign(size_t(w) * h, 0);
  }
};

struct PatchSynthesisOptions {
  int patch_px = 5;           // patch side, odd
  int levels = 0;             // pyramid levels; 0: until the smaller image's short side is ~32 px
  int iterations = 6;         // PatchMatch + vote rounds at each level
  int finest_iterations = 0;  // at the finest level; 0: the same as `iterations`
  // Occupancy penalty per use of a source patch beyond its uniform share, in units of the mean
  // patch distance per channel of a good match; 0 lets the best patches repeat.
  float uniformity = 1;
  uint32_t seed = 1;
  // A field to start from (the target's size, every entry a usable source centre or −1 for
  // none): then only the finest level runs, `finest_iterations` rounds (a turntable's next frame
  // seeded by the previous one's field; Jamriška et al., "Stylizing video by example", 2019).
  const NearestField* initial = nullptr;
  // When the source holds several views of one picture (its turned copies): per source pixel,
  // the picture's pixel it shows (x, y interleaved; −1, −1 for none). Pixels that show one
  // pixel share one occupancy count, so that turning the picture does not multiply its patches'
  // share. Null: each source pixel counts for itself.
  const std::vector<int32_t>* shown = nullptr;
  bool IsValid(std::string* why) const;
};

struct PatchSynthesisResult {
  FeatureImage target;  // the target with its style channels synthesised (weighted as given)
  NearestField field;
  double mean_distance = 0;  // the final field's mean patch distance per pixel and channel
  int levels = 0;
};

// `source_valid` (one byte a source pixel, nonzero where usable) marks the source regions; a patch
// is used only where it lies whole inside one region of equal nonzero label, so that separate
// pieces of paper laid side by side are never straddled. `target` holds the target's guides (its
// style channels are ignored). Throws InputError when the source has no usable patch.
PatchSynthesisResult SynthesizePatches(const FeatureImage& source,
                                       const std::vector<uint8_t>& source_labels,
                                       const FeatureImage& target,
                                       const PatchSynthesisOptions& options);

// The style channels of `target` voted from the field: each pixel the mean of the source pixels
// that the patches covering it put there.
void VoteStyle(const FeatureImage& source, const NearestField& field, int patch_px,
               FeatureImage* target);

// The largest connected set of target pixels (4-neighbours) whose field is one rigid shift of the
// source, counted only where `counted` (one byte a target pixel, empty: everywhere) is nonzero:
// a pasted piece of the source.
size_t LargestCopiedChunk(const NearestField& field, const std::vector<uint8_t>& counted);

}  // namespace campelo
