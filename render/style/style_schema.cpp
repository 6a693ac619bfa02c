#include "render/style/style_schema.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/format.h"

namespace campelo {
namespace {

using K = StyleKeyKind;

#define CAMPELO_FIELD(member) [](Style& s) -> StyleField { return &s.member; }

const std::vector<StyleKey> kKeys = {
    // §3.3 lines.
    {"lines.enabled", K::kBool, 0, 1, 0, 0, "draw any lines at all", CAMPELO_FIELD(lines.enabled)},
    {"lines.silhouettes", K::kBool, 0, 1, 0, 0, "object-space silhouette edges (eq. 1)",
     CAMPELO_FIELD(lines.silhouettes)},
    {"lines.borders", K::kBool, 0, 1, 0, 0, "edges with one adjacent triangle",
     CAMPELO_FIELD(lines.borders)},
    {"lines.creases", K::kBool, 0, 1, 0, 0, "edges sharper than crease_angle_deg",
     CAMPELO_FIELD(lines.creases)},
    {"lines.crease_angle_deg", K::kNumber, 0, 180, 5, 180,
     "degrees between face normals above which an edge is a crease",
     CAMPELO_FIELD(lines.crease_angle_deg)},
    {"lines.visibility_tolerance_px", K::kNumber, 0, 100, 0, 0,
     "item-buffer visibility: a line sample within this many pixel footprints of the G-buffer "
     "depth is visible",
     CAMPELO_FIELD(lines.visibility_tolerance_px)},
    {"lines.depth_gain", K::kNumber, 0, 1e4, 0, 400,
     "normal-depth lines: strength per depth step, relative to the model size",
     CAMPELO_FIELD(lines.depth_gain)},
    {"lines.normal_gain", K::kNumber, 0, 100, 0, 40,
     "normal-depth lines: strength per (1 - cos) of the normal step",
     CAMPELO_FIELD(lines.normal_gain)},
    {"lines.threshold", K::kNumber, 0, 0.99, 0, 0.9,
     "normal-depth strengths below this are no line", CAMPELO_FIELD(lines.threshold)},
    {"lines.depth_slope_compensation", K::kNumber, 0, 100, 0, 0,
     "discounts the depth step a slanted plane makes on its own; 0 = the paper's plain "
     "difference",
     CAMPELO_FIELD(lines.depth_slope_compensation)},
    {"lines.geometry_weight", K::kNumber, 0, 1, 0, 1,
     "share of the object-space lines in the composite (§3.3, Fig. 11e: 0.3)",
     CAMPELO_FIELD(lines.geometry_weight)},
    {"lines.normal_depth_weight", K::kNumber, 0, 1, 0, 1,
     "share of the normal-depth lines in the composite (0.7)",
     CAMPELO_FIELD(lines.normal_depth_weight)},
    {"lines.suggestive", K::kBool, 0, 1, 0, 0,
     "suggestive contours (DeCarlo et al. 2003, image space): valleys of n·v, where the surface "
     "turns away and back without a contour; a third family beside the object-space and "
     "normal-depth lines, off in every preset",
     CAMPELO_FIELD(lines.suggestive)},
    {"lines.suggestive_threshold", K::kNumber, 1e-3, 1, 1e-3, 0.2,
     "how much lower n·v must lie at a valley's floor than suggestive_radius_px across it for a "
     "suggestive contour to begin (full strength at twice it); lower draws more",
     CAMPELO_FIELD(lines.suggestive_threshold)},
    {"lines.suggestive_radius_px", K::kNumber, 0.5, 256, 1, 32,
     "pixels (at lines.reference_height_px) across a valley of n·v at which its depth is "
     "measured: small finds fine folds, large broad ones",
     CAMPELO_FIELD(lines.suggestive_radius_px)},
    {"lines.geometry_blur_px", K::kNumber, 0, 20, 0, 0,
     "Gaussian sigma, pixels, of the slight blur on the object-space lines",
     CAMPELO_FIELD(lines.geometry_blur_px)},
    {"lines.brightness_dark", K::kNumber, 0, 1, 0, 1,
     "brightness (luma) of the strongest line (§3.3.1)", CAMPELO_FIELD(lines.brightness_dark)},
    {"lines.brightness_light", K::kNumber, 0, 1, 0, 0,
     "lightest brightness still a line; lighter is the anti-aliased fringe",
     CAMPELO_FIELD(lines.brightness_light)},
    {"lines.width_px", K::kNumber, 0.25, 50, 0.25, 5,
     "line width in pixels at reference_height_px (§3.3.1: one or two pixels at 1024)",
     CAMPELO_FIELD(lines.width_px)},
    {"lines.reference_height_px", K::kNumber, 16, 65536, 0, 0,
     "image height at which widths and spacings are given; they scale with the image height",
     CAMPELO_FIELD(lines.reference_height_px)},
    {"lines.ink_color", K::kColor, 0, 1, 0, 0,
     "per-channel darkening weight of the ink: (1,1,1) a neutral multiply, less red reads as "
     "sepia",
     CAMPELO_FIELD(lines.ink_color)},
    // Pen strokes (render/lines/pen_strokes.h).
    {"pen.enabled", K::kBool, 0, 1, 0, 0,
     "draw the object-space lines as strokes (taper, ink by the light, waver, density); false = "
     "§3.3's uniform lines",
     CAMPELO_FIELD(pen.enabled)},
    {"pen.ink", K::kNumber, 0, 1, 0, 1,
     "the strokes' darkening weight in the line composite (in place of lines.geometry_weight)",
     CAMPELO_FIELD(pen.ink)},
    {"pen.max_length_px", K::kNumber, 4, 4096, 4, 300,
     "strokes are split at about this length (pixels at lines.reference_height_px, ±35%)",
     CAMPELO_FIELD(pen.max_length_px)},
    {"pen.split_angle_deg", K::kNumber, 1, 180, 1, 180,
     "strokes are split where the chain turns by more than this",
     CAMPELO_FIELD(pen.split_angle_deg)},
    {"pen.width_scale", K::kNumber, 0.1, 10, 0.1, 4,
     "stroke width over lines.width_px where the ink is heaviest", CAMPELO_FIELD(pen.width_scale)},
    {"pen.taper", K::kNumber, 0, 0.5, 0, 0.5,
     "share of the stroke's length over which each end narrows to a point",
     CAMPELO_FIELD(pen.taper)},
    {"pen.lost_light", K::kNumber, 0.05, 1, 0.05, 1,
     "N·L at which a line is lost in the light (its ink weight reaches pen.light_weight)",
     CAMPELO_FIELD(pen.lost_light)},
    {"pen.light_weight", K::kNumber, 0, 1, 0, 1,
     "ink weight of a line in full light; below 0.25 the stroke breaks there",
     CAMPELO_FIELD(pen.light_weight)},
    {"pen.shade_weight", K::kNumber, 0, 2, 0, 2, "ink weight where N·L ≤ 0 (1 = the full line)",
     CAMPELO_FIELD(pen.shade_weight)},
    {"pen.wobble_px", K::kNumber, 0, 10, 0, 3,
     "sideways waver of the pen in pixels (at lines.reference_height_px), fixed to the surface",
     CAMPELO_FIELD(pen.wobble_px)},
    {"pen.wobble_scale_px", K::kNumber, 1, 1000, 0, 0, "wavelength of the waver along the line",
     CAMPELO_FIELD(pen.wobble_scale_px)},
    {"pen.density_target", K::kNumber, 0, 1, 0, 1,
     "line ink per pixel (stroke widths and normal-depth strength) over a 13 px window above "
     "which interior lines thin and short ones go; 0 = off (the paper)",
     CAMPELO_FIELD(pen.density_target)},
    {"pen.min_length_px", K::kNumber, 0, 1000, 0, 50,
     "interior strokes shorter than this are dropped first where lines crowd",
     CAMPELO_FIELD(pen.min_length_px)},
    // §3.4 shading.
    {"shading.model", K::kShadingModel, 0, 0, 0, 0,
     "media (the drawing media: bistre wash below the paper, white heightening as strokes "
     "above it; the wash.* and heightening.* keys), section3 (§3.4 as written, once named campelo: "
     "paper at the "
     "darkest tone, white diffuse and specular added), phong, toon (bi-tonal paper or wash), flat "
     "(paper only)",
     CAMPELO_FIELD(shading.model)},
    {"shading.ambient_brightness", K::kNumber, 0, 1, 0, 1,
     "§3.4.1: the darkest tone of the drawing (luma)", CAMPELO_FIELD(shading.ambient_brightness)},
    {"shading.diffuse", K::kNumber, 0, 2, 0, 1, "white added where N·L = 1",
     CAMPELO_FIELD(shading.diffuse)},
    {"shading.diffuse_exponent", K::kNumber, 0.1, 16, 0.1, 6,
     "diffuse white = diffuse × (N·L)^exponent; 1 is plain Phong, larger keeps half-lit parts "
     "near the paper",
     CAMPELO_FIELD(shading.diffuse_exponent)},
    {"shading.specular", K::kNumber, 0, 2, 0, 1, "strength of the white gouache highlight",
     CAMPELO_FIELD(shading.specular)},
    {"shading.shininess", K::kNumber, 1, 10000, 1, 200, "Phong exponent of the highlight",
     CAMPELO_FIELD(shading.shininess)},
    {"shading.toon_threshold", K::kNumber, -1, 1, 0, 0,
     "toon model: N·L below which the wash tone is used", CAMPELO_FIELD(shading.toon_threshold)},
    {"shading.toon_wash_color", K::kColor, 0, 1, 0, 0, "toon model: the wash colour (RGB)",
     CAMPELO_FIELD(shading.toon_wash_color)},
    {"shading.object_color", K::kColor, 0, 1, 0, 0, "phong model: the diffuse colour (RGB)",
     CAMPELO_FIELD(shading.object_color)},
    {"shading.smooth_angle_deg", K::kNumber, 0, 180, 0, 0,
     "crease angle, degrees: faces meeting at more than this are shaded apart (hard edges)",
     CAMPELO_FIELD(shading.smooth_angle_deg)},
    // §3.5 shadows.
    {"shadows.enabled", K::kBool, 0, 1, 0, 0, "cast shadows from the shadow map",
     CAMPELO_FIELD(shadows.enabled)},
    {"shadows.map_scale", K::kNumber, 0.25, 8, 0, 0,
     "shadow map size over the viewport size (§3.5: 2)", CAMPELO_FIELD(shadows.map_scale)},
    {"shadows.bias_texels", K::kNumber, 0, 100, 0, 10, "constant depth bias, shadow-map texels",
     CAMPELO_FIELD(shadows.bias_texels)},
    {"shadows.slope_bias", K::kNumber, 0, 100, 0, 0, "extra bias × tan(angle to the light)",
     CAMPELO_FIELD(shadows.slope_bias)},
    {"shadows.pcf_radius", K::kInteger, 0, 32, 0, 8,
     "percentage-closer filter radius, shadow-map texels (kernel 2r+1)",
     CAMPELO_FIELD(shadows.pcf_radius)},
    // §3.6 paper.
    {"paper.color", K::kColor, 0, 1, 0, 0, "the prepared paper (RGB, encoded)",
     CAMPELO_FIELD(paper.color)},
    {"paper.background", K::kColor, 0, 1, 0, 0,
     "the sheet around the figure (RGB); absent: the paper colour",
     CAMPELO_FIELD(paper.background)},
    {"paper.grain", K::kNumber, 0, 0.5, 0, 0.2,
     "amplitude of the paper grain (multiplicative value noise); 0 = none",
     CAMPELO_FIELD(paper.grain)},
    {"paper.grain_scale_px", K::kNumber, 0.25, 100, 0, 0,
     "feature size of the grain, pixels at the reference height",
     CAMPELO_FIELD(paper.grain_scale_px)},
    {"paper.fibre", K::kNumber, 0, 1, 0, 1,
     "the tooth's stretch along the sheet's x: 1 = fibres three times longer than wide (the "
     "first release's sheet), 0 = an even speckle, as the old sheets' tooth reads",
     CAMPELO_FIELD(paper.fibre)},
    {"paper.mottle", K::kNumber, 0, 0.5, 0, 0.2,
     "amplitude of the low-frequency mottle of the sheet's tone (multiplicative); 0 = none",
     CAMPELO_FIELD(paper.mottle)},
    {"paper.mottle_scale_px", K::kNumber, 2, 2000, 0, 0,
     "feature size of the mottle, pixels at the reference height",
     CAMPELO_FIELD(paper.mottle_scale_px)},
    {"paper.edge_darkening", K::kNumber, 0, 0.5, 0, 0.3,
     "ageing: share of the tone lost toward the sheet's corners; 0 = none",
     CAMPELO_FIELD(paper.edge_darkening)},
    {"paper.foxing", K::kNumber, 0, 0.05, 0, 0.02,
     "ageing: share of the sheet covered by brown foxing spots; 0 = none",
     CAMPELO_FIELD(paper.foxing)},
    {"paper.age", K::kNumber, 0, 1, 0, 1,
     "ageing: how far the sheet has faded toward the warm grey of old paper (a tint of the whole "
     "image); 0 = the fresh paper.color",
     CAMPELO_FIELD(paper.age)},
    {"paper.seed", K::kInteger, 0, 1000000, 0, 0,
     "the drawing's random seed: the sheet, the wash's pigment and where the heightening strokes "
     "lie; another seed, another piece of paper and another hand",
     CAMPELO_FIELD(paper.seed)},
    // The media model's wash (render/media/wash.h).
    {"wash.color", K::kColor, 0, 1, 0, 0,
     "transmittance of the fullest wash per channel (what it multiplies the paper by); warm "
     "bistre absorbs more blue than red",
     CAMPELO_FIELD(wash.color)},
    {"wash.depth", K::kNumber, 0, 1, 0, 1,
     "wash density in the deepest shadow: 0 none, 1 the full colour", CAMPELO_FIELD(wash.depth)},
    {"wash.threshold", K::kNumber, -1, 1, -1, 1, "N·L below which the wash begins",
     CAMPELO_FIELD(wash.threshold)},
    {"wash.softness", K::kNumber, 0.01, 2, 0.01, 2,
     "N·L range over which the wash grows from nothing to wash.depth",
     CAMPELO_FIELD(wash.softness)},
    {"wash.passes", K::kInteger, 1, 8, 1, 8,
     "graded layers of wash, each with its own edge; 1 = one smooth wash",
     CAMPELO_FIELD(wash.passes)},
    {"wash.edge_darkening", K::kNumber, 0, 2, 0, 1,
     "extra pigment at the inner edge of each pass, as a share of its density",
     CAMPELO_FIELD(wash.edge_darkening)},
    {"wash.pigment_variation", K::kNumber, 0, 1, 0, 0.6,
     "low-frequency unevenness of the wash density (share)", CAMPELO_FIELD(wash.pigment_variation)},
    {"wash.granulation", K::kNumber, 0, 1, 0, 1,
     "pigment settling in the paper's tooth: share of the density varied by the grain",
     CAMPELO_FIELD(wash.granulation)},
    {"wash.cast_shadow", K::kNumber, 0, 1, 0, 1,
     "wash density of a cast shadow falling on a lit surface", CAMPELO_FIELD(wash.cast_shadow)},
    {"wash.shadow_soften_px", K::kNumber, 0, 64, 0, 10,
     "sigma in pixels (at lines.reference_height_px) of the blur that softens cast-shadow edges",
     CAMPELO_FIELD(wash.shadow_soften_px)},
    {"wash.cavity", K::kNumber, 0, 1, 0, 1,
     "wash density laid in recesses whatever the light (depth unsharp masking, Luft et al. "
     "2006): at 1, a recess as deep as it is wide takes the full wash; 0 = none",
     CAMPELO_FIELD(wash.cavity)},
    {"wash.cavity_radius_px", K::kNumber, 0.5, 64, 1, 12,
     "sigma in pixels (at lines.reference_height_px) of the neighbourhood a recess is measured "
     "against: small finds the gaps between curls, large the eye sockets",
     CAMPELO_FIELD(wash.cavity_radius_px)},
    {"wash.envelope", K::kNumber, 0, 1, 0, 1,
     "the chiaroscuro envelope: ground wash over the figure but its lit planes, share of "
     "wash.depth; 0 = none",
     CAMPELO_FIELD(wash.envelope)},
    {"wash.accent", K::kNumber, 0, 1, 0, 1,
     "the darkest darks: strength of the deeper bistre accents laid in the deepest recesses "
     "(eye corners, nostrils, the mouth's line, under the chin); 0 = none",
     CAMPELO_FIELD(wash.accent)},
    {"wash.accent_threshold", K::kNumber, 0, 1, 0, 1,
     "how deep a recess must be (its depth over its width) for an accent to begin; higher = "
     "fewer, smaller accents",
     CAMPELO_FIELD(wash.accent_threshold)},
    {"wash.accent_color", K::kColor, 0, 1, 0, 0,
     "transmittance of the fullest accent per channel (what it multiplies the washed paper by)",
     CAMPELO_FIELD(wash.accent_color)},
    {"wash.contour_pool", K::kNumber, 0, 2, 0, 1,
     "the wash pooling darker along the figure's contour where it is in shade, as a brush wash "
     "dries at its rim (Bousseau et al. 2006's edge darkening at the figure's edge, not at each "
     "pass): a share of the wash's own density; 0 = none",
     CAMPELO_FIELD(wash.contour_pool)},
    {"wash.contour_pool_px", K::kNumber, 0.5, 128, 1, 32,
     "how far inward from the contour the pooling fades (Gaussian sigma, pixels at "
     "lines.reference_height_px)",
     CAMPELO_FIELD(wash.contour_pool_px)},
    // The media model's white heightening (render/media/heightening.h).
    {"heightening.medium", K::kHeighteningMedium, 0, 0, 0, 0,
     "gouache (opaque white laid with the brush) or chalk (strokes broken by the paper's tooth)",
     CAMPELO_FIELD(heightening.medium)},
    {"heightening.color", K::kColor, 0, 1, 0, 0, "the white (RGB, encoded)",
     CAMPELO_FIELD(heightening.color)},
    {"heightening.threshold", K::kNumber, -1, 1, -1, 1, "N·L above which heightening begins",
     CAMPELO_FIELD(heightening.threshold)},
    {"heightening.softness", K::kNumber, 0.01, 2, 0.01, 2,
     "N·L range over which heightening grows to full", CAMPELO_FIELD(heightening.softness)},
    {"heightening.density", K::kNumber, 0, 1, 0, 1, "share of the stroke seeds drawn at full light",
     CAMPELO_FIELD(heightening.density)},
    {"heightening.spacing_px", K::kNumber, 1, 256, 1, 20,
     "mean distance in pixels (at lines.reference_height_px) between stroke seeds on the surface",
     CAMPELO_FIELD(heightening.spacing_px)},
    {"heightening.length_px", K::kNumber, 1, 512, 1, 60,
     "stroke length in pixels (at lines.reference_height_px) at full light",
     CAMPELO_FIELD(heightening.length_px)},
    {"heightening.width_px", K::kNumber, 0.25, 32, 0.25, 5,
     "stroke width in pixels (at lines.reference_height_px) at its widest",
     CAMPELO_FIELD(heightening.width_px)},
    {"heightening.taper", K::kNumber, 0, 0.5, 0, 0.5,
     "share of the stroke's length over which each end narrows to a point",
     CAMPELO_FIELD(heightening.taper)},
    {"heightening.opacity", K::kNumber, 0, 1, 0, 1, "opacity of a stroke at full light",
     CAMPELO_FIELD(heightening.opacity)},
    {"heightening.hand_angle_deg", K::kNumber, -180, 180, -90, 90,
     "hatching direction where the light is even (a plane), degrees counter-clockwise from the "
     "image's x axis",
     CAMPELO_FIELD(heightening.hand_angle_deg)},
    {"heightening.hand_bias", K::kNumber, 0, 10, 0, 2,
     "how strongly the hand's direction bends the isophote tangent (0: the isophotes alone)",
     CAMPELO_FIELD(heightening.hand_bias)},
    {"heightening.angle_jitter_deg", K::kNumber, 0, 90, 0, 45,
     "random turn of each stroke, degrees", CAMPELO_FIELD(heightening.angle_jitter_deg)},
    {"heightening.highlight_lines", K::kNumber, 0, 1, 0, 1,
     "opacity of the white lines on thin bright ridges; 0 = none",
     CAMPELO_FIELD(heightening.highlight_lines)},
    {"heightening.body", K::kNumber, 0, 1, 0, 1,
     "thin smooth white laid under the strokes on the very top of the light (share of the white)",
     CAMPELO_FIELD(heightening.body)},
    {"heightening.hatch", K::kNumber, 0, 1, 0, 1,
     "white hatching: share of its strokes drawn at full light; 0 = none",
     CAMPELO_FIELD(heightening.hatch)},
    {"heightening.hatch_threshold", K::kNumber, 0, 1, 0, 0.8,
     "heightening share above which the white hatching begins",
     CAMPELO_FIELD(heightening.hatch_threshold)},
    {"heightening.hatch_softness", K::kNumber, 0.01, 1, 0.01, 1,
     "heightening share range over which the white hatching grows to full",
     CAMPELO_FIELD(heightening.hatch_softness)},
    {"heightening.hatch_spacing_px", K::kNumber, 1, 256, 2, 24,
     "distance between neighbouring white hatch lines, pixels",
     CAMPELO_FIELD(heightening.hatch_spacing_px)},
    {"heightening.hatch_length_px", K::kNumber, 1, 1024, 4, 120,
     "length of a white hatch stroke, pixels", CAMPELO_FIELD(heightening.hatch_length_px)},
    {"heightening.hatch_width_px", K::kNumber, 0.25, 16, 0.25, 4,
     "width of a white hatch stroke at its widest, pixels",
     CAMPELO_FIELD(heightening.hatch_width_px)},
    {"heightening.hatch_opacity", K::kNumber, 0, 1, 0, 1, "opacity of a white hatch stroke",
     CAMPELO_FIELD(heightening.hatch_opacity)},
    {"heightening.hatch_angle_deg", K::kNumber, -180, 180, -90, 90,
     "white hatch direction on a plane facing the reference camera, degrees counter-clockwise "
     "from its x axis",
     CAMPELO_FIELD(heightening.hatch_angle_deg)},
    {"heightening.hatch_cross", K::kNumber, 0, 1, 0, 1,
     "share of the crossing white set's strokes where the light is fullest",
     CAMPELO_FIELD(heightening.hatch_cross)},
    {"heightening.hatch_cross_angle_deg", K::kNumber, -180, 180, -90, 90,
     "the crossing white set's direction, as hatch_angle_deg",
     CAMPELO_FIELD(heightening.hatch_cross_angle_deg)},
    {"heightening.hatch_patch_px", K::kNumber, 0, 512, 0, 160,
     "the white hatching laid in sets about this size across (pixels at "
     "lines.reference_height_px), each at its own angle; 0 = one set of parallel planes",
     CAMPELO_FIELD(heightening.hatch_patch_px)},
    {"heightening.hatch_form", K::kNumber, 0, 1, 0, 1,
     "how far each white set turns from hatch_angle_deg to run around its form (across its "
     "greatest curvature): 0 = all at the hand's angle, 1 = cross-contour where the form is "
     "curved one way",
     CAMPELO_FIELD(heightening.hatch_form)},
    {"heightening.hatch_patch_jitter_deg", K::kNumber, 0, 90, 0, 30,
     "each white set turned by up to this many degrees either way, as a hand's sets differ",
     CAMPELO_FIELD(heightening.hatch_patch_jitter_deg)},
    // The media model's pen hatching in the shade (render/media/hatching.h).
    {"hatching.density", K::kNumber, 0, 1, 0, 1,
     "share of the hatch strokes drawn in full shade; 0 = no hatching",
     CAMPELO_FIELD(hatching.density)},
    {"hatching.threshold", K::kNumber, 0, 1, 0, 0.8, "wash density above which hatching begins",
     CAMPELO_FIELD(hatching.threshold)},
    {"hatching.softness", K::kNumber, 0.01, 1, 0.01, 1,
     "wash density range over which hatching grows to full", CAMPELO_FIELD(hatching.softness)},
    {"hatching.spacing_px", K::kNumber, 1, 256, 2, 24,
     "distance between neighbouring hatch lines on a plane facing the eye, pixels",
     CAMPELO_FIELD(hatching.spacing_px)},
    {"hatching.length_px", K::kNumber, 1, 1024, 4, 120, "length of a hatch stroke, pixels",
     CAMPELO_FIELD(hatching.length_px)},
    {"hatching.gap", K::kNumber, 0, 0.9, 0, 0.8,
     "mean share of each hatch line left as gaps between its strokes", CAMPELO_FIELD(hatching.gap)},
    {"hatching.width_px", K::kNumber, 0.25, 16, 0.25, 4, "width of a hatch stroke at its widest",
     CAMPELO_FIELD(hatching.width_px)},
    {"hatching.taper", K::kNumber, 0, 0.5, 0, 0.5,
     "share of the length over which each end of a hatch stroke narrows to a point",
     CAMPELO_FIELD(hatching.taper)},
    {"hatching.opacity", K::kNumber, 0, 1, 0, 1, "ink of a hatch stroke (1: as dark as the lines)",
     CAMPELO_FIELD(hatching.opacity)},
    {"hatching.angle_deg", K::kNumber, -180, 180, -90, 90,
     "hatch direction on a plane facing the reference camera, degrees counter-clockwise from its "
     "x axis; the hatch lines are the surface's sections by parallel planes, fixed to the model",
     CAMPELO_FIELD(hatching.angle_deg)},
    {"hatching.cross", K::kNumber, 0, 1, 0, 1,
     "share of the strokes of a second, crossing layer laid in the deepest shade; 0 = none",
     CAMPELO_FIELD(hatching.cross)},
    {"hatching.cross_angle_deg", K::kNumber, -180, 180, -90, 90,
     "the crossing layer's direction, as hatching.angle_deg",
     CAMPELO_FIELD(hatching.cross_angle_deg)},
    {"hatching.wobble_px", K::kNumber, 0, 16, 0, 2, "sideways waver of the hatch strokes, pixels",
     CAMPELO_FIELD(hatching.wobble_px)},
    {"hatching.restraint", K::kNumber, 0, 1, 0, 1,
     "1: the hatching takes no pixel below the tone of the full wash, so the darkest shade does "
     "not become darker (paper §1.1) and strokes fade into the deepest wash; 0: unbounded",
     CAMPELO_FIELD(hatching.restraint)},
    {"hatching.patch_px", K::kNumber, 0, 512, 0, 160,
     "the shade hatching laid in sets about this size across (pixels at "
     "lines.reference_height_px), each at its own angle; 0 = one set of parallel planes",
     CAMPELO_FIELD(hatching.patch_px)},
    {"hatching.form", K::kNumber, 0, 1, 0, 1,
     "how far each set turns from angle_deg to run around its form (across its greatest "
     "curvature, Hertzmann & Zorin 2000): 0 = all at the hand's angle, 1 = cross-contour where "
     "the form is curved one way",
     CAMPELO_FIELD(hatching.form)},
    {"hatching.patch_jitter_deg", K::kNumber, 0, 90, 0, 30,
     "each set turned by up to this many degrees either way, as a hand's sets differ",
     CAMPELO_FIELD(hatching.patch_jitter_deg)},
    // §3.4.1 light.
    {"light.direction", K::kDirection, -1e3, 1e3, 0, 0,
     "toward the light in the reference camera frame (x right, y up, z toward the viewer); "
     "normalised",
     CAMPELO_FIELD(light.direction)},
    // Drawing by example (render/exemplar/): read only when a render is given an exemplar.
    {"exemplar.patch_px", K::kInteger, 3, 15, 3, 11,
     "patch side in exemplar pixels (odd): larger keeps longer strokes whole, smaller follows "
     "the guides closer",
     CAMPELO_FIELD(exemplar.patch_px)},
    {"exemplar.levels", K::kInteger, 0, 8, 0, 0,
     "pyramid levels of the synthesis; 0: automatic, the coarsest about 32 px",
     CAMPELO_FIELD(exemplar.levels)},
    {"exemplar.iterations", K::kInteger, 1, 50, 1, 12, "PatchMatch and vote rounds at each level",
     CAMPELO_FIELD(exemplar.iterations)},
    {"exemplar.uniformity", K::kNumber, 0, 100, 0, 10,
     "cost of using an exemplar patch beyond its uniform share, in mean patch distances: higher "
     "spreads the drawing's marks over the figure, 0 lets the best few repeat",
     CAMPELO_FIELD(exemplar.uniformity)},
    {"exemplar.style_weight", K::kNumber, 0, 100, 0, 10,
     "weight of the marks agreeing with their neighbours' (coherent strokes)",
     CAMPELO_FIELD(exemplar.style_weight)},
    {"exemplar.wash_weight", K::kNumber, 0, 100, 0, 20,
     "weight of the guides' agreement in wash (darkness below the paper)",
     CAMPELO_FIELD(exemplar.wash_weight)},
    {"exemplar.white_weight", K::kNumber, 0, 100, 0, 20,
     "weight of the guides' agreement in white (brightness above the paper)",
     CAMPELO_FIELD(exemplar.white_weight)},
    {"exemplar.line_weight", K::kNumber, 0, 100, 0, 20,
     "weight of the guides' agreement in thin dark marks (the pen's lines)",
     CAMPELO_FIELD(exemplar.line_weight)},
    {"exemplar.figure_weight", K::kNumber, 0, 100, 0, 40,
     "weight of figure against blank sheet: the render's sheet is made of the exemplar's paper",
     CAMPELO_FIELD(exemplar.figure_weight)},
    {"exemplar.tone_weight", K::kNumber, 0, 100, 0, 20,
     "weight of the guides' agreement in the wide-blurred value (where a patch sits in the whole)",
     CAMPELO_FIELD(exemplar.tone_weight)},
    {"exemplar.orientation_weight", K::kNumber, 0, 100, 0, 20,
     "weight of the marks' direction agreeing (structure tensor of both pictures): the "
     "drawing's hatching turned to run where the render's strokes run, around the form",
     CAMPELO_FIELD(exemplar.orientation_weight)},
    {"exemplar.rotations", K::kInteger, 1, 12, 1, 12,
     "copies of the exemplar turned in equal steps over 180 degrees, so that its hatching can "
     "be laid at any angle; 1 = only as drawn",
     CAMPELO_FIELD(exemplar.rotations)},
    {"exemplar.mark_scale", K::kNumber, 0.25, 4, 0.25, 4,
     "size of the marks relative to the figure: 1 as in the exemplar, 2 twice as coarse",
     CAMPELO_FIELD(exemplar.mark_scale)},
    {"exemplar.max_magnification", K::kNumber, 1, 16, 1, 8,
     "the exemplar's pixels are enlarged at most this much onto the render: a small crop then "
     "gives finer marks than mark_scale asks instead of a blurred picture",
     CAMPELO_FIELD(exemplar.max_magnification)},
    {"exemplar.keep_lines", K::kNumber, 0, 1, 0, 1,
     "the render's pen lines drawn over the result in the exemplar's darkest ink (0: the "
     "patches' own lines only)",
     CAMPELO_FIELD(exemplar.keep_lines)},
    {"exemplar.coherent_iterations", K::kInteger, 1, 50, 1, 8,
     "a turntable's frames after the first: rounds at the finest level, started from the "
     "previous frame's field reprojected through the surface",
     CAMPELO_FIELD(exemplar.coherent_iterations)},
};

#undef CAMPELO_FIELD

std::string Range(const StyleKey& k) {
  switch (k.kind) {
    case K::kBool:
      return "true/false";
    case K::kShadingModel:
      return "media/campelo/phong/toon/flat";
    case K::kHeighteningMedium:
      return "gouache/chalk";
    case K::kInteger:
      return std::to_string(int(k.lo)) + "..." + std::to_string(int(k.hi));
    default:
      return ShortestDecimal(k.lo) + "..." + ShortestDecimal(k.hi);
  }
}

std::string ValueText(Style& s, const StyleKey& k) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, float>) return ShortestDecimal(*p);
        if constexpr (std::is_same_v<T, int>) return std::to_string(*p);
        if constexpr (std::is_same_v<T, bool>) return *p ? "true" : "false";
        if constexpr (std::is_same_v<T, glm::vec3>)
          return "[" + ShortestDecimal(p->x) + ", " + ShortestDecimal(p->y) + ", " +
                 ShortestDecimal(p->z) + "]";
        if constexpr (std::is_same_v<T, ShadingModel>) return ShadingModelName(*p);
        if constexpr (std::is_same_v<T, HeighteningMedium>) return HeighteningMediumName(*p);
      },
      k.field(s));
}

// A float as the double its shortest decimal names (0.3, not 0.30000001192092896).
double AsDecimal(float v) {
  const std::string text = ShortestDecimal(v);
  double d = v;
  std::from_chars(text.data(), text.data() + text.size(), d);
  return d;
}

nlohmann::json KeySchema(Style& s, const StyleKey& k) {
  using nlohmann::json;
  json j;
  auto component = [&] { return json{{"type", "number"}, {"minimum", k.lo}, {"maximum", k.hi}}; };
  switch (k.kind) {
    case K::kNumber:
      j = component();
      break;
    case K::kInteger:
      j = {{"type", "integer"}, {"minimum", int(k.lo)}, {"maximum", int(k.hi)}};
      break;
    case K::kBool:
      j = {{"type", "boolean"}};
      break;
    case K::kColor:
    case K::kDirection:
      j = {{"type", "array"}, {"items", component()}, {"minItems", 3}, {"maxItems", 3}};
      break;
    case K::kShadingModel:
      j = {{"enum", {"media", "section3", "phong", "toon", "flat", "campelo"}}};
      break;
    case K::kHeighteningMedium:
      j = {{"enum", {"gouache", "chalk"}}};
      break;
  }
  j["description"] = std::string(k.help) +
                     (k.kind == K::kDirection ? " (normalised on reading; never all zero)" : "");
  j["default"] = std::visit(
      [](auto* p) -> json {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, glm::vec3>)
          return json::array({AsDecimal(p->x), AsDecimal(p->y), AsDecimal(p->z)});
        else if constexpr (std::is_same_v<T, float>)
          return AsDecimal(*p);
        else if constexpr (std::is_same_v<T, ShadingModel>)
          return ShadingModelName(*p);
        else if constexpr (std::is_same_v<T, HeighteningMedium>)
          return HeighteningMediumName(*p);
        else
          return json(*p);
      },
      k.field(s));
  return j;
}

}  // namespace

nlohmann::json StyleJsonSchema(const Style& defaults) {
  using nlohmann::json;
  Style s = defaults;
  json presets = json::array();
  for (const char* name : kPresetNames) presets.push_back(name);
  for (const PresetAlias& alias : kPresetAliases) presets.push_back(alias.old_name);
  json properties = {{"$schema", {{"type", "string"}}},
                     {"comment", {{"type", "string"}, {"description", "free text, ignored"}}},
                     {"name", {{"type", "string"}, {"description", "the style's name"}}},
                     {"preset",
                      {{"enum", presets},
                       {"description", "the preset the file's keys change (default campelo)"},
                       {"default", "campelo"}}}};
  for (const StyleKey& k : kKeys) {
    json& section = properties[k.Section()];
    if (section.is_null())
      section = {
          {"type", "object"}, {"properties", json::object()}, {"additionalProperties", false}};
    section["properties"][k.Name()] = KeySchema(s, k);
  }
  return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
          {"$id", "https://campelo.example/schemas/style.schema.json"},
          {"title", "A campelo style file (render --style, calibrate fit/match -o, tune)"},
          {"description",
           "Every key is optional: a file changes its preset's values. Generated from the style "
           "key table (render/style/style_schema.cpp) by `campelo style schema`."},
          {"type", "object"},
          {"properties", properties},
          {"additionalProperties", false}};
}

std::string StyleKey::Section() const {
  const std::string k = key;
  return k.substr(0, k.find('.'));
}

std::string StyleKey::Name() const {
  const std::string k = key;
  return k.substr(k.find('.') + 1);
}

const std::vector<StyleKey>& StyleKeys() { return kKeys; }

const StyleKey* FindStyleKey(const std::string& dotted_key) {
  for (const StyleKey& k : kKeys)
    if (dotted_key == k.key) return &k;
  return nullptr;
}

double GetStyleScalar(const Style& style, const StyleKey& key) {
  Style copy = style;
  const StyleField field = key.field(copy);
  if (auto* f = std::get_if<float*>(&field)) return **f;
  if (auto* i = std::get_if<int*>(&field)) return **i;
  if (auto* b = std::get_if<bool*>(&field)) return **b ? 1.0 : 0.0;
  throw std::logic_error(std::string("style key ") + key.key + " is not a scalar");
}

void SetStyleScalar(Style* style, const StyleKey& key, double value, const std::string& source) {
  const StyleField field = key.field(*style);
  auto fail = [&](const std::string& why) {
    throw InputError(source + ": style key '" + key.key + "' " + why);
  };
  if (!std::isfinite(value)) fail("must be a finite number");
  if (auto* b = std::get_if<bool*>(&field)) {
    if (value != 0 && value != 1) fail("must be 0 or 1 (false or true)");
    **b = value != 0;
    return;
  }
  if (auto* f = std::get_if<float*>(&field)) {
    // Checked as the float it is stored as: the bounds are floats, and a bound like 0.1f is
    // written "0.1", which as a double lies just below it.
    const float v = float(value);
    if (!std::isfinite(v) || v < float(key.lo) || v > float(key.hi))
      fail("is " + ShortestDecimal(value) + ", outside [" + ShortestDecimal(float(key.lo)) + ", " +
           ShortestDecimal(float(key.hi)) + "]");
    **f = v;
    return;
  }
  if (value < key.lo || value > key.hi)
    fail("is " + ShortestDecimal(value) + ", outside [" + ShortestDecimal(key.lo) + ", " +
         ShortestDecimal(key.hi) + "]");
  auto* i = std::get_if<int*>(&field);
  if (!i) fail("is not a number key");
  if (value != std::floor(value)) fail("must be an integer");
  **i = int(value);
}

double ClampToStyleRange(const char* dotted_key, double value) {
  const StyleKey* key = FindStyleKey(dotted_key);
  if (!key) throw std::logic_error(std::string("no style key ") + dotted_key);
  return std::clamp(value, key->lo, key->hi);
}

std::string StyleKeysTable(const Style& defaults) {
  Style s = defaults;
  std::ostringstream out;
  out << "| key | default | range | meaning |\n|---|---|---|---|\n";
  for (const StyleKey& k : kKeys)
    out << "| `" << k.key << "` | " << ValueText(s, k) << " | " << Range(k) << " | " << k.help
        << " |\n";
  return out.str();
}

}  // namespace campelo
