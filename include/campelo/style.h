// campelo's public tier: the style: every constant of the paper's pipeline (§3.3 lines, §3.4
// shading, §3.5 shadows, §3.6 composition) in one plain struct. Its JSON form is the contract
// between calibrate/ and render/. Brightness everywhere is Rec.601 luma of the encoded value, 0
// black .. 1 white.
#pragma once

#include <glm/glm.hpp>
#include <iterator>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace campelo {

enum class ShadingModel {
  kMedia,     // the drawing media (§1.1.2): bistre wash below the paper, white heightening laid as
              // strokes above it, through a tone table (render/media/tone_table.h)
  kSection3,  // §3.4: ambient = paper at the darkest tone, diffuse intensity and specular as white
  kPhong,     // plain Phong with a white diffuse colour
  kToon,      // bi-tonal: paper or wash (the manner of "Sacrifício Pagão", the paper's Fig. 24)
  kFlat,      // paper colour only (line drawings)
};

struct LineStyle {
  bool enabled = true;
  // Object-space feature edges (§3.3, eq. 1).
  bool silhouettes = true;
  bool borders = true;
  bool creases = true;
  float crease_angle_deg =
      60.0f;  // dihedral angle between face normals above which an edge is a crease
  // Item-buffer visibility (§3.3): a sample is visible when within this many pixel footprints of
  // the G-buffer depth (or on its own face, or next to the background).
  float visibility_tolerance_px = 2.0f;
  // Image-space normal-depth lines (§3.3): strength = depth_gain * Δdepth / model size +
  // normal_gain * (1 - cos Δnormal), cut below `threshold`, clamped to 1.
  float depth_gain = 150.0f;
  float normal_gain = 16.0f;
  float threshold = 0.15f;
  float depth_slope_compensation = 1.5f;  // see NormalDepthLines; 0 = the paper's plain difference
  // Composition (§3.3, Fig. 11e): 30% geometry + 70% normal-depth.
  float geometry_weight = 0.3f;
  float normal_depth_weight = 0.7f;
  float geometry_blur_px = 0.6f;  // Gaussian sigma of the slight blur on geometry lines
  // Suggestive contours (render/lines/suggestive_contours.h), beyond the paper: off in every
  // preset.
  bool suggestive = false;
  float suggestive_threshold = 0.03f;  // how much lower n·v lies than across the valley
  float suggestive_radius_px = 4.0f;   // how far across the valley it is compared
  // Tone (§3.3.1): the strongest line has brightness `brightness_dark`; lines proper lie in
  // [brightness_dark, brightness_light]; lighter values are the anti-aliased fringe.
  float brightness_dark = 0.4f;
  float brightness_light = 0.8f;
  // Width (§3.3.1: one or two pixels at 1024 px, scaled with the image height).
  float width_px = 1.75f;
  float reference_height_px = 1024.0f;
  // Per-channel darkening weight of the ink: (1,1,1) is a neutral multiply; less red
  // absorption reads as sepia / bistre.
  glm::vec3 ink_color{0.8f, 0.95f, 1.0f};
};

// Pen strokes (render/lines/pen_strokes.h): the visible object-space lines drawn as strokes, in the
// manner of Freestyle's stroke shaders (Grabli et al., TOG 2010): chains split at sharp turns,
// where the light takes the line away and at a maximum length; each tapering at both ends, its
// ink heavier on the shade side and lost in strong light (after Goodwin et al.'s isophote
// distance, NPAR 2007), wavering a little; and fewer interior lines where they crowd (after
// Grabli, Durand & Sillion, PG 2004), never the outer contour. Sizes in pixels at
// lines.reference_height_px. enabled = false is §3.3's uniform lines.
struct PenStyle {
  bool enabled = true;
  // The strokes' weight in the line composite, in place of lines.geometry_weight (§3.3's 0.3,
  // for its uniform lines laid under the normal-depth lines): the quill's line is the darkest
  // mark of these drawings.
  float ink = 0.9f;
  float max_length_px = 60.0f;    // strokes are split at about this length (jittered ±35%)
  float split_angle_deg = 50.0f;  // and where the chain turns by more than this
  float width_scale = 1.8f;       // stroke width over lines.width_px at its heaviest
  float taper = 0.3f;             // share of the length over which each end narrows
  float lost_light = 0.9f;        // N·L at which a line is lost in the light
  float light_weight = 0.3f;      // ink weight there (1 = as heavy as in shade)
  float shade_weight = 1.0f;      // ink weight where N·L ≤ 0
  float wobble_px = 0.5f;         // sideways waver of the pen, pixels
  float wobble_scale_px = 40.0f;  // its wavelength along the line
  float density_target = 0.15f;   // line ink per pixel over a 13 px window above which interior
                                  // lines are thinned and short ones dropped; 0 = off
  float min_length_px = 8.0f;     // interior strokes shorter than this go first where crowded

  bool operator==(const PenStyle&) const = default;
};

struct ShadingStyle {
  ShadingModel model = ShadingModel::kMedia;
  float ambient_brightness = 0.55f;  // §3.4.1: the darkest tone of the drawing
  float diffuse = 0.24f;             // white added at N·L = 1 (lit regions mostly 0.6–0.8)
  // White gouache is laid where the light is strong: diffuse white = diffuse × (N·L)^exponent.
  // 1 is the paper's plain Phong diffuse; larger keeps half-lit parts near the paper tone.
  float diffuse_exponent = 1.6f;
  float specular = 0.2f;         // white gouache highlight strength
  float shininess = 40.0f;       // Phong exponent
  float toon_threshold = 0.35f;  // N·L below which the toon model uses the wash tone
  glm::vec3 toon_wash_color{0.62f, 0.49f, 0.35f};
  glm::vec3 object_color{1.0f, 1.0f, 1.0f};  // diffuse colour of the plain Phong model
  float smooth_angle_deg = 40.0f;  // vertex normals further than this from the face normal: faceted
};

struct ShadowStyle {
  bool enabled = true;
  float map_scale = 2.0f;    // §3.5: the shadow map is twice the viewport in both directions
  float bias_texels = 1.5f;  // constant depth bias, in shadow-map texels
  float slope_bias = 1.0f;   // extra bias × tan(angle to the light)
  int pcf_radius = 2;        // percentage-closer filter radius in shadow-map texels (kernel 2r+1)
};

struct PaperStyle {
  glm::vec3 color{0.55f, 0.635f, 0.72f};  // the blue prepared paper; also the background
  glm::vec3 background{0.55f, 0.635f, 0.72f};
  // The sheet's texture (render/sheet/paper_texture.h), multiplied into the whole image, background
  // included. Amplitudes are multiplicative; sizes in pixels at lines.reference_height_px.
  // Defaults: inside what the style profile (evaluate/style_profile.h) measures on the blank
  // paper of the four shared sheets at head scale — grain sd 0.008–0.017, mottle 0.008–0.039 —
  // at its low end, near the Veronese sheet (about 0.010 and 0.009 at any resolution).
  float grain = 0.075f;         // the tooth: fine value noise; 0 = none
  float grain_scale_px = 5.0f;  // feature size of the tooth
  float fibre = 1.0f;    // the tooth's stretch along x: 1 fibres (3:1), 0 an even speckle (campelo)
  float mottle = 0.10f;  // low-frequency unevenness of the sheet's tone; 0 = none
  float mottle_scale_px = 30.0f;  // feature size of the mottle
  // Ageing, off by default: the tone darkening toward the sheet's edges (share of the tone lost
  // at the corners), and foxing (brown spots, their share of the sheet).
  float edge_darkening = 0.0f;
  float foxing = 0.0f;
  // How far the sheet has faded with age, 0 = the fresh `color` and `background` .. 1 = the warm
  // grey of old sheets (render/sheet/paper_texture.h, kAgedSheet); the media keep their colours.
  // A style fitted to a scan measures the sheet as it is now and sets 0.
  float age = 0.0f;  // the campelo preset: 0.7
  int seed = 1;      // the sheet: another seed, another piece of paper

  bool operator==(const PaperStyle&) const = default;
};

// The media model's wash (render/media/wash.h): a transparent pigment multiplied over the paper
// where the tone table puts shadow, laid in graded passes, darker at the edges of each pass, its
// density varied by the pigment and settling in the paper's tooth (Bousseau et al., NPAR 2006;
// Montesdeoca et al., 2017). Sizes in pixels at lines.reference_height_px.
struct WashStyle {
  // Transmittance of the fullest wash per channel (what it multiplies the paper by): warm
  // bistre absorbs more blue than red.
  glm::vec3 color{0.80f, 0.67f, 0.52f};
  float depth = 0.75f;           // density in the deepest shadow, 0 none .. 1 the full colour
  float threshold = 0.30f;       // N·L below which the wash begins
  float softness = 0.65f;        // N·L range over which it grows from nothing to `depth`
  int passes = 3;                // graded layers, each with its own edge; 1 = one smooth wash
  float edge_darkening = 0.35f;  // extra pigment at the inner edge of each pass (share of density)
  float pigment_variation = 0.18f;  // low-frequency unevenness of the density (share)
  float granulation = 0.35f;        // pigment settling in the paper's tooth (share)
  float cast_shadow = 0.75f;        // density in a cast shadow on a lit surface
  float shadow_soften_px = 2.5f;    // sigma of the blur that softens cast-shadow edges
  // Wash laid in the recesses, whatever the light (between curls, in the eye socket, at the
  // lips' corners), as the artist fills them: density added where the surface lies behind its
  // neighbourhood (depth unsharp masking). 0 = none.
  float cavity = 1.0f;
  float cavity_radius_px = 6.0f;  // sigma in pixels of the neighbourhood a recess is measured in
  // The chiaroscuro envelope: a ground wash over the whole figure but its lit planes (where the
  // heightening share is 0), as the drawings first bring the head down into a mid-dark before
  // the lights are laid; a share of `depth`. 0 = none; the campelo preset: 0.3.
  float envelope = 0.0f;
  // The darkest darks: small accents of a deeper bistre laid by the brush in the deepest
  // recesses (render/media/wash.h, LayDarkAccents), below the wash and the line. accent: their
  // strength, 0 = none (the campelo preset: 0.85); accent_threshold: how deep a recess must be
  // (depth over width, 0..1) for one to begin; accent_color: what the fullest accent multiplies
  // the washed paper by.
  float accent = 0.0f;
  float accent_threshold = 0.05f;
  glm::vec3 accent_color{0.42f, 0.33f, 0.25f};
  // The wash pooling along the figure's contour in the shade, where a brush-laid wash dries
  // darker at its rim (render/media/wash.h, PoolWashAtContour): extra density, a share of the
  // wash's own, fading over contour_pool_px inward. 0 = none (the campelo preset: 0.5).
  float contour_pool = 0.0f;
  float contour_pool_px = 7.0f;

  bool operator==(const WashStyle&) const = default;
};

enum class HeighteningMedium {
  kGouache,  // opaque white laid with the brush: strokes cover the paper
  kChalk,    // white chalk: strokes broken by the paper's tooth
};

// The media model's white heightening (render/media/heightening.h): strokes laid on the lit planes,
// attached to the surface (seeds are samples of the mesh, so an orbit moves them with it), drawn
// along the isophotes (lines of equal N·L), tapering, their density and opacity following the
// light; plus white highlight lines on thin bright ridges (Lee et al., SIGGRAPH 2007). Sizes in
// pixels at lines.reference_height_px.
struct HeighteningStyle {
  HeighteningMedium medium = HeighteningMedium::kGouache;
  glm::vec3 color{0.98f, 0.97f, 0.93f};  // the white, slightly warm
  float threshold = 0.5f;                // N·L above which heightening begins
  float softness = 0.45f;                // N·L range over which it grows to full
  float density = 1.0f;                  // share of the stroke seeds drawn at full light, 0..1
  float spacing_px = 13.0f;              // mean distance between stroke seeds on the surface
  float length_px = 28.0f;               // stroke length at full light
  float width_px = 4.0f;                 // stroke width at its widest
  float taper = 0.35f;            // share of the length over which each end narrows to a point
  float opacity = 0.95f;          // of a stroke at full light
  float hand_angle_deg = 60.0f;   // hatching direction where the light is even (a plane),
                                  // counter-clockwise from the image's x axis
  float hand_bias = 0.35f;        // how strongly the hand's direction bends the isophote one
  float angle_jitter_deg = 6.0f;  // random turn of each stroke
  float highlight_lines = 0.7f;   // opacity of the white ridge lines; 0 = none
  float body = 0.15f;             // thin smooth white under the strokes at full light
  // White hatching: fine parallel strokes along the surface's sections by a family of planes
  // fixed to the model (as the pen's hatching, render/media/hatching.h), massed on the lit
  // planes, the tone given by how many of a nested set are drawn (Praun et al., SIGGRAPH 2001),
  // a second crossing set where the light is fullest; as the white of the drawings' heads, laid
  // in sets that curve with the form rather than as isolated strokes. 0 = none.
  float hatch = 0.9f;             // share of the hatch strokes drawn at full light
  float hatch_threshold = 0.12f;  // heightening share above which they begin
  float hatch_softness = 0.55f;   // share range over which they grow to full
  float hatch_spacing_px = 7.0f;  // distance between neighbouring lines on a plane
  float hatch_length_px = 36.0f;  // length of a stroke along its line
  float hatch_width_px = 1.7f;    // width of a stroke at its widest
  float hatch_opacity = 0.8f;     // of a stroke
  float hatch_angle_deg = 20.0f;  // direction on a plane facing the reference camera
  float hatch_cross = 0.35f;      // share of the crossing set's strokes at full light
  float hatch_cross_angle_deg = -35.0f;
  float hatch_patch_px = 0.0f;          // the white sets' patches, as hatching.patch_px
  float hatch_form = 0.0f;              // as hatching.form
  float hatch_patch_jitter_deg = 8.0f;  // as hatching.patch_jitter_deg

  bool operator==(const HeighteningStyle&) const = default;
};

// The media model's pen hatching in the shade (render/media/hatching.h). Sizes in pixels at
// lines.reference_height_px.
struct HatchingStyle {
  float density = 0.85f;    // share of the hatch strokes drawn in full shade, 0 = no hatching
  float threshold = 0.2f;   // wash density above which hatching begins
  float softness = 0.45f;   // wash density range over which it grows to full
  float spacing_px = 6.0f;  // distance between neighbouring hatch lines on a plane facing the eye
  float length_px = 28.0f;  // length of a stroke along its line
  float gap = 0.25f;        // mean share of each line left as a gap between its strokes
  float width_px = 1.1f;    // stroke width at its widest
  float taper = 0.3f;       // share of the length over which each end narrows to a point
  float opacity = 0.6f;     // ink of a stroke (1 = as dark as the pen lines)
  float angle_deg = 55.0f;  // stroke direction on a plane facing the reference camera,
                            // counter-clockwise from its x axis
  float cross = 0.4f;       // share of the strokes of a second, crossing layer in the deepest shade
  float cross_angle_deg = 15.0f;  // that layer's direction, as angle_deg
  float wobble_px = 0.4f;         // sideways waver of the pen
  float restraint = 1.0f;  // 1: the ink takes no pixel below the tone of the full wash (§1.1:
                           // "the areas that were darkest do not become darker"); 0: unbounded
  // Sets that follow the form (render/media/hatch_patches.h): the strokes laid in patches about
  // patch_px across, each turned from angle_deg toward running around its form by `form`.
  float patch_px = 0.0f;          // a patch's size; 0 = one set of parallel planes everywhere
  float form = 0.0f;              // 0 = every patch at angle_deg, 1 = across the form's curvature
  float patch_jitter_deg = 8.0f;  // each patch turned by up to this either way

  bool operator==(const HatchingStyle&) const = default;
};

// Drawing by example (render/exemplar/): the procedural render's marks replaced by a drawing's,
// patch by patch, where the two pictures' guides agree. Used only when a render is given an
// exemplar (`campelo render --exemplar`); weights are relative, 0 leaves a guide out.
struct ExemplarStyle {
  int patch_px = 5;            // patch side in exemplar pixels, odd
  int levels = 0;              // pyramid levels; 0: automatic (coarsest about 32 px)
  int iterations = 8;          // PatchMatch and vote rounds at each level
  float uniformity = 1.0f;     // cost of reusing a patch beyond its share: spreads the marks
  float style_weight = 3.0f;   // the marks' agreement with their neighbours (coherence)
  float wash_weight = 3.0f;    // agreement in wash (darkness below the paper)
  float white_weight = 3.0f;   // agreement in white (brightness above the paper)
  float line_weight = 1.0f;    // agreement in thin dark marks (the pen)
  float figure_weight = 8.0f;  // figure against blank sheet: the paper comes from the paper
  float tone_weight = 1.0f;    // agreement in the wide-blurred value (where in the whole)
  // Agreement in the marks' direction (the structure tensor of both pictures): hatching runs
  // where the render's strokes run, around the statue's form, not where the drawing's ran.
  float orientation_weight = 0.5f;
  // Copies of the exemplar turned in equal steps over 180°, so that a direction the drawing
  // hatched in only one way can be found at any angle; 1 = the drawing as it lies.
  int rotations = 1;
  float mark_scale = 1.0f;  // marks' size relative to the figure, 1 = as in the exemplar
  // The exemplar's pixels are magnified at most this much: a low-resolution crop gives finer
  // marks than mark_scale asks rather than a blurred picture.
  float max_magnification = 2.0f;
  // The render's pen lines (contours, creases, suggestive contours) drawn over the result in the
  // exemplar's darkest ink: patches alone break a contour into the exemplar's fragments.
  float keep_lines = 0.8f;
  // A turntable's frames after the first start from the previous frame's field and run this
  // many rounds at the finest level only.
  int coherent_iterations = 2;

  bool operator==(const ExemplarStyle&) const = default;
};

struct LightStyle {
  // Direction toward the light in the reference camera frame (x right, y up, z toward the
  // viewer). Default §3.4.1: 45° above the horizontal, from the upper left and in front.
  glm::vec3 direction{-0.5f, 0.70710678f, 0.5f};
};

struct Style {
  std::string name = "campelo";
  LineStyle lines;
  PenStyle pen;
  ShadingStyle shading;
  ShadowStyle shadows;
  PaperStyle paper;
  WashStyle wash;
  HeighteningStyle heightening;
  HatchingStyle hatching;
  LightStyle light;
  ExemplarStyle exemplar;

  // False and an explanation naming the key when a value is out of range.
  bool IsValid(std::string* why) const;
};

// Presets: "campelo" (the drawing media), "section3" (the paper's §3 as this toolkit rendered it
// through 0.1: its shading model on a nearly flat sheet, so the paper's figures can be
// reproduced), "phong", "toon", "lines". An old name (kPresetAliases) gives its new preset,
// named by the new name. Throws InputError otherwise.
Style PresetStyle(const std::string& name);
inline constexpr const char* kPresetNames[] = {"campelo", "section3", "phong", "toon", "lines"};
// Names a preset had before, still read everywhere a preset is (flags, style files, Python).
struct PresetAlias {
  const char* old_name;
  const char* name;
};
inline constexpr PresetAlias kPresetAliases[] = {{"paper", "section3"}};
// The preset `name` means: its new name when it is an alias, else itself.
std::string CanonicalPresetName(const std::string& name);

// The one style parser (keys, ranges and help: the schema table, `campelo style schema`). An
// optional "preset" key picks the base, else `default_preset`; every other key overrides it.
// Unknown keys, wrong types and out-of-range values are InputErrors naming `source` and the dotted
// key.
Style StyleFromJson(const nlohmann::json& json, const std::string& source,
                    const std::string& default_preset = "campelo");
// JSON text through StyleFromJson; a syntax error names `source`, the line and the column.
Style StyleFromJsonText(const std::string& text, const std::string& source,
                        const std::string& default_preset = "campelo");
// A style file through StyleFromJson; a JSON syntax error names the line and column.
Style LoadStyle(const std::string& path, const std::string& default_preset = "campelo");
// What a command's --style/--preset pair asks for: the file (its own preset wins over
// `preset`), else the preset, else the campelo default.
Style ResolveStyle(const std::string& style_path, const std::string& preset);
// Every key (shortest round-trip decimals), readable by StyleFromJson.
nlohmann::json StyleToJson(const Style& style);
void SaveStyle(const Style& style, const std::string& path);

const char* ShadingModelName(ShadingModel model);
const char* HeighteningMediumName(HeighteningMedium medium);

}  // namespace campelo
