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
      "## Scores\n\n`lines_score` and `illumination_score` are 10 × the mean of exp(−d/τ) over "
      "their distances (the other columns); `overall_score` averages what each pair asked for.");
  nb->Table("scores = pd.read_csv(REPORT + 'scores.csv')\nscores", "scores.csv");
  nb->Figure(Snippet("evaluation_scores"), "contact_sheet.png");
  nb->Markdown(
      "## Contact sheet\n\nEach pair: render crop, drawing crop, their line masks, their tone "
      "histograms relative to paper, the scores (the manner of the paper's Fig. 16).");
  nb->Figure("display(Image(REPORT + 'contact_sheet.png'))", "contact_sheet.png");
}

}  // namespace campelo::notebook
