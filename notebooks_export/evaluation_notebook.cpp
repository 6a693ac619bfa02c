#include "core/json_reader.h"
#include "notebooks_export/report_notebooks.h"

namespace campelo::notebook {

void BuildEvaluationNotebook(Builder* nb, const std::string& setup, const std::string& provenance) {
  const std::string path = nb->Path("results.json");
  const nlohmann::json results = ReadJsonFile(path);
  JsonReader top(results, path);
  top.Objects("pairs", /*required=*/true);  // the scores themselves come from scores.csv
  nb->Markdown(
      "# Renders scored against drawings (paper §3.2, §3.6)\n\nCrops of the same topology "
      "compared characteristic by characteristic by `campelo evaluate`; 10 = indistinguishable "
      "by these measures.");
  nb->Markdown(provenance);
  nb->Code(setup);
  nb->Markdown(
      "## Scores\n\nEach pair's render and drawing regions are profiled (tone, wash, strokes, "
      "heightening, paper; all relative to the paper) and compared statistic by statistic: a "
      "similarity exp(-d/tau) per statistic, `lines_score`, `illumination_score` and "
      "`texture_score` 10 x the mean similarity of their statistics, times the drawing judge's "
      "probability that the render is a drawing at all; `overall_score` is what the pair asked "
      "for (`both`: the three and the judge's own similarity). "
      "The other columns are the distances.");
  nb->Table("scores = pd.read_csv(REPORT + 'scores.csv')\nscores", "scores.csv");
  nb->Figure(Snippet("evaluation_scores"), "contact_sheet.png");
  nb->Markdown(
      "## Contact sheet\n\nEach pair: render crop, drawing crop, their dark (brown) and white "
      "(blue) stroke maps, every profile statistic of both with its similarity, and the scores "
      "(the manner of the paper's Fig. 16).");
  nb->Figure("display(Image(REPORT + 'contact_sheet.png'))", "contact_sheet.png");
}

}  // namespace campelo::notebook
