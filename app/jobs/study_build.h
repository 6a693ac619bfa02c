// `campelo study build STUDY.json -o DIR`: the paper's questionnaire material (§4: 28 pairs of
// crops, a render beside a drawing, each judged on one characteristic) made from a study file,
// in the folder `campelo survey serve` runs and `survey report` reads.
//
// Study file (JSON; paths relative to it; every key checked, unknown keys refused):
//   size       render size N or [W, H] (default 512)
//   questions  [{"question": N, "characteristic": "lines"|"illumination"|"both",
//                "scope", "expected" ("H" "MH" "M" "ML" "L"), "text",
//                "render": {"mesh" (absent: the built-in scene), "model_up", "azimuth",
//                           "elevation", "style" (preset or .json), "crop": [x, y, w, h]}
//                        | {"image", "crop"},
//                "drawing": {"scan", "crop"}}]
//   controls   [{"question": N, "repeats": M}]: question N shows question M's pair again (the
//              paper's control pair Q5/Q11, for consistency)
// DIR gets pairs/qN_render.png, pairs/qN_drawing.png, questions.csv and contact_sheet.png,
// written whole or not at all. Each mesh is loaded, and its BVH built, once.
#pragma once

#include <string>

namespace campelo {

struct StudyBuildSummary {
  int questions = 0, controls = 0, renders = 0, meshes_loaded = 0;
};

StudyBuildSummary BuildStudy(const std::string& study_path, const std::string& out_dir);

}  // namespace campelo
