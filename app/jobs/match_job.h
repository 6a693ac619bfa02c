// The path-based job behind `campelo calibrate match`: the drawings' crops loaded and profiled
// (one target, averaged over several sheets), the mesh and start style loaded, the light fitted
// from guides when given, the match run (evaluate/style_match.h), then the matched style and the
// report written. Everything is checked before anything is written.
#pragma once

#include <string>
#include <vector>

#include "evaluate/style_match.h"
#include "render/view/view.h"

namespace campelo {

struct MatchTarget {
  std::string scan_path;
  ProfileRegion region;  // the crop, the figure polygon, the blank paper
};

struct MatchJobOptions {
  std::vector<MatchTarget> targets;  // one or more drawings
  std::string mesh_path;             // empty: the built-in scene
  View view;                         // the camera; its size is set by the match
  std::string start_style_path;      // optional: the style to start from
  std::string preset = "campelo";    // else this preset
  std::string guides_path;           // optional: light guides (the light is then held)
  std::string output_path;           // the matched style .json (required)
  std::string report_dir;            // optional
  StyleMatchOptions match;
  bool IsValid(std::string* why) const;
};

// Throws InputError naming the file and the problem; nothing is written then.
StyleMatchSummary RunMatchJob(const MatchJobOptions& options, const MatchProgress& progress = {});

}  // namespace campelo
