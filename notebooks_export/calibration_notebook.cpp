#include "core/format.h"
#include "core/json_reader.h"
#include "notebooks_export/report_notebooks.h"

namespace campelo::notebook {

void BuildCalibrationNotebook(Builder* nb, const std::string& setup,
                              const std::string& provenance) {
  const std::string path = nb->Path("result.json");
  const nlohmann::json result = ReadJsonFile(path);
  JsonReader top(result, path);  // checks that it is an object
  // A closed-loop match writes its convergence; a fit does not. Each is titled for what it did.
  if (nb->Has("convergence.csv"))
    nb->Markdown(
        "# Closed-loop style match (paper §5)\n\nWhat `campelo calibrate match` changed in the "
        "style so that renders of the mesh profile like the drawing's crop: render, profile, "
        "compare, adjust, until the distance stopped falling.");
  else
    nb->Markdown(
        "# Style calibration (paper §3.3.1, §3.4.1, §3.5.1)\n\nWhat `campelo calibrate` fitted "
        "from the drawing: line tones and widths, the light from guide lines, the tones of "
        "paper, shadow and light.");
  nb->Markdown(provenance);
  nb->Code(setup);
  nlohmann::json shown = result;
  shown.erase("style");
  nb->Text(Snippet("calibration_result"), shown.dump(1));
  if (nb->Has("line_histogram.csv")) {
    nb->Markdown(
        "## Lines\n\nThe brightness histogram of the line pixels (the paper's Fig. 9): stroke "
        "cores dark, the anti-aliased fringe grey (left out of the fit); dashed, the fitted "
        "range (p5–p95 of the cores).");
    // `calibrate lines` writes the line fields at the top; `calibrate fit` under "lines".
    JsonReader lines = top.Has("lines") ? top.Object("lines") : top;
    double low = 0, high = 1;
    lines.Read("brightness_low", &low, -1e9, 1e9);
    lines.Read("brightness_high", &high, -1e9, 1e9);
    nb->Figure(Snippet("calibration_line_histogram", {{"BRIGHTNESS_LOW", ShortestDecimal(low)},
                                                      {"BRIGHTNESS_HIGH", ShortestDecimal(high)}}),
               "line_histogram.png");
    nb->Text(Snippet("calibration_line_widths"),
             "stroke widths along the skeleton, pixels (see line_widths.csv)");
  }
  if (nb->Has("guides.csv")) {
    nb->Markdown(
        "## Light\n\nEach guide from its shadow point to the object point, coloured by its "
        "residual from the fitted direction (outliers in magenta).");
    nb->Figure(Snippet("calibration_guides"), "guides.png");
    nb->Table("g", "guides.csv");
  }
  if (nb->Has("tones.csv")) {
    nb->Markdown(
        "## Tones\n\nPaper colour, darkest tone, lit range and highlights, and the shading "
        "parameters they map to.");
    nb->Table("pd.read_csv(REPORT + 'tones.csv')", "tones.csv");
  }
  if (nb->Has("convergence.csv")) {
    nb->Markdown(
        "## Closed-loop match\n\nThe drawing's crop, the start style's render and the matched "
        "render (`calibrate match`: render, profile, compare, adjust).");
    nb->Figure("display(Image(REPORT + 'contact_sheet.png'))", "contact_sheet.png");
    nb->Markdown(
        "The profile distance of each render (the mean over the profile's statistics of d/τ, "
        "capped at 4) and the best so far.");
    nb->Figure(Snippet("match_convergence"), "convergence.png");
    nb->Markdown(
        "Each statistic: the drawing's value, the start style's and the matched render's, and "
        "their distances in units of τ (inside the drawing's tolerance when at most 1).");
    nb->Table("pd.read_csv(REPORT + 'profile.csv')", "profile.csv");
    nb->Markdown("What the match changed in the style (`style.json` is the matched style).");
    nb->Table("pd.read_csv(REPORT + 'style_diff.csv')", "style_diff.csv");
  }
  if (nb->Has("preview.png")) {
    nb->Markdown("## Preview\n\nThe built-in scene rendered in the fitted style (`style.json`).");
    nb->Figure("display(Image(REPORT + 'preview.png'))", "preview.png");
  }
}

}  // namespace campelo::notebook
