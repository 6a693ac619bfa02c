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
//              or, for a forced choice, {"question", "kind": "choice", "prompt", "scope",
//                "a": {"condition", then as render}, "b": {"condition", then as render}}
//   controls   [{"question": N, "repeats": M}]: question N shows question M's pair again (the
//              paper's control pair Q5/Q11, for consistency)
//   scale      {"lo", "hi", "low_label", "high_label"} (default 0..10)
//   intro, instructions, consent, thanks: the researcher's words (texts.json)
//   demographics [{"name", "label", "type": "text"|"number"|"choice", …}] (study_fields.h)
// DIR gets pairs/qN_render.png, pairs/qN_drawing.png (qN_a.png, qN_b.png for a choice),
// questions.csv, texts.json and contact_sheet.png,
// written whole or not at all. Each mesh is loaded, and its BVH built, once.
#pragma once

#include <string>

namespace campelo {

struct StudyBuildSummary {
  int questions = 0, controls = 0, renders = 0, meshes_loaded = 0;
};

// An existing study folder is replaced only with `force`, and never when a database it was
// served with holds votes (InputError naming the folder and the database).
StudyBuildSummary BuildStudy(const std::string& study_path, const std::string& out_dir,
                             bool force = false);

}  // namespace campelo
