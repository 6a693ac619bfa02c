// The report of a closed-loop style match (evaluate/style_match.h): what a person needs to
// judge it — the drawing crop beside the start and matched renders, how the distance fell, the
// profile term by term, and what the match changed in the style.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "evaluate/style_match.h"

namespace campelo {

// The summary as JSON: how it ended, distances, scores, shares inside tolerance, keys, the
// closed-form keys held, the style diff, and the matched style.
nlohmann::json MatchSummaryToJson(const StyleMatchSummary& summary);
// The terminal's summary: a few lines.
std::string MatchSummaryText(const StyleMatchSummary& summary);

// dir/: contact_sheet.png (drawing | start | matched), convergence.csv/.png/.svg (distance per
// render and best so far), profile.csv (statistic, drawing, start, matched, d/τ before and
// after), style_diff.csv, style.json (matched), result.json and summary.md (a calibration report
// for `campelo export notebook`). Each file atomically.
void WriteMatchReport(const StyleMatchSummary& summary, const std::string& dir);

}  // namespace campelo
