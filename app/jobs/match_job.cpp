#include "app/jobs/match_job.h"

#include "calibrate/guides.h"
#include "calibrate/light_fit.h"
#include "calibrate/scan_image.h"
#include "core/error.h"
#include "core/file_util.h"
#include "evaluate/match_report.h"

namespace campelo {

bool MatchJobOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (targets.empty()) return fail("no drawing to match (a scan and its --rect)");
  if (output_path.empty()) return fail("the matched style needs an output path (-o)");
  for (const MatchTarget& t : targets)
    if (t.scan_path.empty()) return fail("a drawing without a scan path");
  return match.IsValid(why);
}

StyleMatchSummary RunMatchJob(const MatchJobOptions& o, const MatchProgress& progress) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError(why);
  CheckOutputFile(o.output_path);
  if (!o.report_dir.empty()) CheckOutputDir(o.report_dir);
  std::vector<StyleProfile> profiles;
  ProfileOptions profile_options;
  profile_options.height_px = o.match.profile_height;
  for (const MatchTarget& t : o.targets) {
    const Scan scan = LoadScan(t.scan_path);
    profiles.push_back(ComputeProfile(scan.rgb, t.region, t.scan_path, profile_options));
  }
  const StyleProfile target = AverageProfiles(profiles);
  const Style start = ResolveStyle(o.start_style_path, o.preset);
  Style with_light = start;
  bool from_guides = false;
  if (!o.guides_path.empty()) {
    const LightFit fit = FitLight(LoadGuides(o.guides_path), LightFitOptions{});
    with_light.light.direction = glm::vec3(fit.direction);
    from_guides = true;
  }
  View view = o.view;
  const Mesh mesh = LoadMeshForView(o.mesh_path, &view);
  StyleMatchSummary summary =
      MatchStyle(mesh, view, with_light, target, o.match, from_guides, progress);
  // Written last, each atomically: a failure above leaves nothing behind.
  if (!o.report_dir.empty()) WriteMatchReport(summary, o.report_dir);
  SaveStyle(summary.style, o.output_path);
  return summary;
}

}  // namespace campelo
