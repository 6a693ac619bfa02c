#!/usr/bin/env bash
# Regenerates the README's gallery (docs/gallery/) from the current build: Igea, Nefertiti and
# the built-in scene (a cast shadow) in the default style beside heads of the Veronese and
# Parmigianino sheets; the presets on Igea; the built-in scene's passes; the calibration example.
# Usage: scripts/gallery.sh [BUILD_DIR] [SHARED_DIR]
set -euo pipefail
build=${1:-build}
shared=${2:-../shared}
out=docs/gallery
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
campelo="$build/campelo"
mkdir -p "$out"

"$campelo" render "$shared/models/igea.ply" -o "$tmp/igea.png" --size 1024x1024 >/dev/null
"$campelo" render "$shared/models/nefertiti.obj" --model-up +z -o "$tmp/nefertiti.png" \
  --size 1024x1024 >/dev/null
"$campelo" render -o "$tmp/scene.png" --size 1024x1024 --passes "$tmp/passes" >/dev/null
oiiotool "$tmp/igea.png" --ch R,G,B -o "$out/igea_campelo.jpg"
oiiotool "$tmp/nefertiti.png" --ch R,G,B -o "$out/nefertiti_campelo.jpg"
oiiotool "$tmp/scene.png" --ch R,G,B -o "$out/default_scene.jpg"

# The drawings' heads, cropped with a margin and scaled to the same height.
oiiotool "$shared/scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png" \
  --ch R,G,B --cut 200x250+360+330 --resize 0x512 -o "$tmp/veronese.png"
oiiotool "$shared/scans/03_parmigianino_mystic_marriage_pen_sepia_wash_white.png" \
  --ch R,G,B --cut 240x240+630+395 --resize 0x512 -o "$tmp/parmigianino.png"
tiles=()
for f in igea veronese nefertiti parmigianino scene; do
  src="$tmp/$f.png"
  oiiotool "$src" --ch R,G,B --fit:pad=1 512x512 -o "$tmp/tile_$f.png"
  tiles+=("$tmp/tile_$f.png")
done
oiiotool "${tiles[@]}" --mosaic 5x1 -o "$out/comparison.jpg"

# Close-ups at full resolution: Igea's face, and the Veronese head at the same height.
oiiotool "$tmp/igea.png" --ch R,G,B --cut 512x512+256+170 -o "$tmp/igea_face.png"
oiiotool "$shared/scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png" \
  --ch R,G,B --cut 130x130+400+370 --resize 512x512 -o "$tmp/veronese_face.png"
oiiotool "$tmp/igea_face.png" "$tmp/veronese_face.png" --mosaic 2x1 -o "$out/closeup.jpg"

tiles=()
for preset in campelo section3 phong toon lines; do
  "$campelo" render "$shared/models/igea.ply" --preset $preset -o "$tmp/p_$preset.png" \
    --size 512x512 >/dev/null
  oiiotool "$tmp/p_$preset.png" --ch R,G,B -o "$tmp/pt_$preset.png"
  tiles+=("$tmp/pt_$preset.png")
done
oiiotool "${tiles[@]}" --mosaic 5x1 -o "$out/igea_presets.jpg"

tiles=()
for pass in lines_geometry lines_normal_depth shadow wash heightening shading; do
  oiiotool "$tmp/passes/$pass.png" --ch 0,0,0 --resize 384x384 -o "$tmp/pass_$pass.png" 2>/dev/null ||
    oiiotool "$tmp/passes/$pass.png" --resize 384x384 -o "$tmp/pass_$pass.png"
  tiles+=("$tmp/pass_$pass.png")
done
oiiotool "$tmp/passes/shading.png" --ch R,G,B --resize 384x384 -o "$tmp/pass_shading.png"
oiiotool "${tiles[@]}" --mosaic 6x1 -o "$out/default_passes.jpg"


# The scoring example's renders and its contact sheet.
for preset in campelo phong toon lines; do
  "$campelo" render "$shared/models/igea.ply" --preset $preset --size 512x512 \
    -o "docs/evaluation/renders/igea_$preset.png" >/dev/null
done
"$campelo" render "$shared/models/igea.ply" --size 512x512 -o "$tmp/igea512.png" \
  --passes "$tmp/igea512" >/dev/null
cp "$tmp/igea512/mask.png" docs/evaluation/renders/igea_mask.png
"$campelo" evaluate docs/evaluation/igea_vs_veronese.json --out "$tmp/evaluation" >/dev/null
cp "$tmp/evaluation/contact_sheet.png" "$out/contact_sheet_igea_veronese.png"


# Igea's hair at 1024²: the pen's density control off and on, beside the Veronese head.
echo '{"pen": {"density_target": 0}}' >"$tmp/density_off.json"
"$campelo" render "$shared/models/igea.ply" --size 1024x1024 --style "$tmp/density_off.json" \
  -o "$tmp/hair_off.png" >/dev/null
for f in off on; do
  src="$tmp/hair_$f.png"
  [ "$f" = on ] && src="$tmp/igea.png"
  oiiotool "$src" --ch R,G,B --cut 384x384+560+120 -o "$tmp/hair_tile_$f.png"
done
oiiotool "$shared/scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png" \
  --ch R,G,B --cut 110x110+405+365 --resize 384x384 -o "$tmp/hair_veronese.png"
oiiotool "$tmp/hair_tile_off.png" "$tmp/hair_tile_on.png" "$tmp/hair_veronese.png" --mosaic 3x1 \
  -o "$out/hair_density.jpg"
# The calibration example (README "Calibration"): the Veronese sheet fitted, its report's
# figures, and Igea rendered in the fitted style.
"$campelo" calibrate fit "$shared/scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png" \
  --guides docs/calibration/veronese_guides.svg -o docs/calibration/veronese_style.json \
  --report "$tmp/calibration" >/dev/null 2>&1
cp "$tmp/calibration/guides.png" docs/calibration/veronese_guides.png
cp "$tmp/calibration/line_histogram.png" docs/calibration/veronese_line_histogram.png
cp "$tmp/calibration/line_mask_extracted.png" docs/calibration/veronese_line_mask.png
"$campelo" render "$shared/models/igea.ply" --style docs/calibration/veronese_style.json \
  --size 1024x1024 -q -o "$tmp/igea_veronese.png"
oiiotool "$tmp/igea_veronese.png" --ch R,G,B -o "$out/igea_veronese_style.jpg"
echo "wrote $out, docs/calibration and docs/evaluation/renders"
