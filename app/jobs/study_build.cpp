#include "app/jobs/study_build.h"

#include <campelo/style.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/json_reader.h"
#include "core/mat_image.h"
#include "core/parse.h"
#include "core/provenance.h"
#include "render/frame/renderer.h"
#include "render/view/camera.h"
#include "render/view/view.h"
#include "survey/study_db.h"
#include "survey/study_fields.h"

namespace campelo {
namespace fs = std::filesystem;

namespace {

struct Side {
  std::string mesh, image, style = "campelo";  // render side: mesh (may be empty) or image
  std::string condition;                       // a choice question's side: the condition it shows
  glm::vec3 model_up{0, 1, 0};
  float azimuth = 0, elevation = 0;
  bool has_elevation = false;
  std::optional<std::array<double, 4>> crop;
  std::string where;  // the crop's dotted key, for messages
};

struct StudyQuestion {
  int number = 0;
  std::string kind = "rating", characteristic = "both", scope, expected, text;
  Side render, drawing;  // a choice question: A and B
  int repeats = 0;       // > 0: a control showing that question's pair again
};

void RequireFile(JsonReader& r, const char* key, const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) r.Fail(key, "names '" + path + "', which does not exist");
}

Side ReadRender(JsonReader r, const std::string& dir, bool choice = false) {
  Side s;
  s.where = r.Where("crop");
  if (choice) {
    s.condition = r.String("condition");
    if (s.condition.size() > 200) r.Fail("condition", "is over 200 characters");
  }
  if (r.Read("image", &s.image)) {
    s.image = ResolveBeside(dir, s.image);
    RequireFile(r, "image", s.image);
  } else {
    if (r.Read("mesh", &s.mesh)) {
      s.mesh = ResolveBeside(dir, s.mesh);
      RequireFile(r, "mesh", s.mesh);
    }
    ReadModelUp(r, "model_up", &s.model_up);
    r.Read("azimuth", &s.azimuth, -360.0f, 360.0f);
    s.has_elevation = r.Read("elevation", &s.elevation, -89.0f, 89.0f);
    if (r.Read("style", &s.style) && LowerExtension(s.style) == ".json") {
      s.style = ResolveBeside(dir, s.style);
      RequireFile(r, "style", s.style);
    }
  }
  if (r.Has("crop")) s.crop = r.Rect("crop");
  r.Finish();
  return s;
}

Side ReadDrawing(JsonReader r, const std::string& dir) {
  Side s;
  s.where = r.Where("crop");
  s.image = ResolveBeside(dir, r.String("scan"));
  RequireFile(r, "scan", s.image);
  if (r.Has("crop")) s.crop = r.Rect("crop");
  r.Finish();
  return s;
}

// The crop of an image; InputError naming the study key when it leaves the image.
Image Crop(const Image& image, const Side& side, const std::string& study) {
  if (!side.crop) return image;
  const auto [x, y, w, h] = *side.crop;
  if (x < 0 || y < 0 || x + w > image.width || y + h > image.height || w < 8 || h < 8)
    throw FileError(study, "key '" + side.where + "' [" + std::to_string(int(x)) + ", " +
                               std::to_string(int(y)) + ", " + std::to_string(int(w)) + ", " +
                               std::to_string(int(h)) + "] must lie inside the " +
                               std::to_string(image.width) + "×" + std::to_string(image.height) +
                               " image and be at least 8×8");
  Image out(int(w), int(h), image.channels);
  for (int r = 0; r < int(h); ++r)
    for (int c = 0; c < int(w); ++c)
      for (int k = 0; k < image.channels; ++k)
        out.At(c, r, k) = image.At(int(x) + c, int(y) + r, k);
  return out;
}

// One row of the contact sheet: "qN characteristic" above the two crops at 160 px high.
cv::Mat SheetRow(const StudyQuestion& q, const Image& render, const Image& drawing) {
  auto scaled = [](const Image& image) {
    cv::Mat m = ToMat(image), rgb;
    if (image.channels == 1)
      cv::cvtColor(m, rgb, cv::COLOR_GRAY2RGB);
    else if (image.channels == 4)
      cv::cvtColor(m, rgb, cv::COLOR_RGBA2RGB);
    else
      rgb = m;
    cv::Mat out;
    cv::resize(rgb, out, cv::Size(std::max(1, int(std::lround(160.0 * rgb.cols / rgb.rows))), 160),
               0, 0, cv::INTER_AREA);
    out.convertTo(out, CV_8UC3, 255.0);
    return out;
  };
  cv::Mat a = scaled(render), b = scaled(drawing), pair;
  cv::hconcat(std::vector<cv::Mat>{a, cv::Mat(160, 8, CV_8UC3, cv::Scalar(255, 255, 255)), b},
              pair);
  std::string label =
      "q" + std::to_string(q.number) + "  " +
      (q.kind == "choice" ? "choice: A " + q.render.condition + ", B " + q.drawing.condition
                          : q.characteristic);
  if (q.repeats) label += "  (control: repeats q" + std::to_string(q.repeats) + ")";
  int baseline = 0;
  const int text_width = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline).width;
  cv::Mat row(pair.rows + 26, std::max(pair.cols, text_width + 8), CV_8UC3,
              cv::Scalar(255, 255, 255));
  pair.copyTo(row(cv::Rect(0, 26, pair.cols, pair.rows)));
  cv::putText(row, label, cv::Point(4, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(40, 30, 20),
              1, cv::LINE_AA);
  return row;
}

// An existing study is replaced only when asked (--force), and never once votes were cast
// against its pairs: those votes would then describe pictures no longer there. Its databases
// are the ones `survey serve` listed in databases.txt and any *.sqlite inside the folder.
void CheckReplaceableStudy(const std::string& out_dir, bool force) {
  std::error_code ec;
  if (!fs::exists(out_dir, ec) || fs::is_empty(out_dir, ec)) return;
  std::vector<std::string> databases;
  const fs::path list = fs::path(out_dir) / "databases.txt";
  if (fs::is_regular_file(list, ec)) {
    std::istringstream lines(ReadWholeFile(list.string()));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) databases.push_back(line);
  }
  for (const auto& entry : fs::directory_iterator(out_dir, ec))
    if (entry.path().extension() == ".sqlite") databases.push_back(entry.path().string());
  for (const std::string& db : databases) {
    if (!fs::is_regular_file(db, ec)) continue;  // moved or removed since
    int votes = 0;
    try {
      votes = StudyDatabase(db).VoteCount();
    } catch (const InputError& e) {
      throw FileError(out_dir, std::string("was served with a database campelo cannot read (") +
                                   e.what() + "): build the new study into another folder");
    }
    if (votes > 0)
      throw FileError(out_dir, "was served with " + db + ", which holds " + std::to_string(votes) +
                                   " votes cast against these pairs: build the changed study "
                                   "into another folder (or move that database away first)");
  }
  if (!force) throw FileError(out_dir, "is a study already: --force replaces it (it has no votes)");
}

}  // namespace

StudyBuildSummary BuildStudy(const std::string& path, const std::string& out_dir, bool force) {
  CheckOutputDir(out_dir);
  CheckReplaceableReportDir(out_dir, "study build");
  CheckReplaceableStudy(out_dir, force);
  const std::string dir = fs::path(path).parent_path().string();
  const nlohmann::json doc = ReadJsonFile(path);
  if (!doc.is_object()) throw FileError(path, "a study file is a JSON object");
  JsonReader r(doc, path);
  r.Skip("$schema");
  r.Skip("comment");
  int width = 512, height = 512;
  r.ReadSize("size", 16, 4096, &width, &height);
  // The rating scale: any integer range up to 101 marks, with the words at its ends (the
  // paper's 0..10 from "not alike at all" to "alike in every way" when absent).
  int scale_lo = 0, scale_hi = 10;
  std::string low_label = "not alike at all", high_label = "alike in every way";
  // The researcher's words, shown escaped (survey/study_server.h): texts.json in the folder.
  nlohmann::json texts = nlohmann::json::object();
  for (const char* key : {"intro", "instructions", "consent", "thanks"}) {
    std::string text;
    if (!r.Read(key, &text)) continue;
    if (text.size() > 20000) r.Fail(key, "is over 20,000 characters");
    texts[key] = text;
  }
  if (r.Has("scale")) {
    JsonReader s = r.Object("scale");
    scale_lo = s.Integer("lo", -100, 100), scale_hi = s.Integer("hi", -100, 100);
    if (scale_hi <= scale_lo || scale_hi - scale_lo > 100)
      s.Fail("hi", "must lie above lo, at most 100 marks apart");
    s.Read("low_label", &low_label);
    s.Read("high_label", &high_label);
    s.Finish();
  }
  std::vector<StudyQuestion> questions;
  std::set<int> numbers;
  const std::vector<StudyField> fields = ReadStudyFields(r, "demographics");
  if (!fields.empty()) texts["demographics"] = StudyFieldsToJson(fields);
  for (JsonReader q : r.Objects("questions", true)) {
    StudyQuestion s;
    s.number = q.Integer("question", 1, 100000);
    if (!numbers.insert(s.number).second)
      q.Fail("question", "repeats question " + std::to_string(s.number));
    q.ReadChoice("kind", &s.kind, {"rating", "choice"});
    q.Read("scope", &s.scope);
    if (s.kind == "choice") {
      // Two-alternative forced choice: A and B are pictures (a scan's crop, a render) of two
      // conditions; the prompt asks which.
      q.Read("prompt", &s.text);
      if (s.text.size() > 2000) q.Fail("prompt", "is over 2,000 characters");
      for (const char* side : {"a", "b"})
        if (!q.Has(side)) q.Fail(side, "is missing: a choice question shows A and B");
      s.render = ReadRender(q.Object("a"), dir, true);
      s.drawing = ReadRender(q.Object("b"), dir, true);
      if (Lowercase(s.render.condition) == Lowercase(s.drawing.condition))
        q.Fail("b", "shows the condition '" + s.drawing.condition + "' of A: compare two");
    } else {
      q.ReadChoice("characteristic", &s.characteristic, {"lines", "illumination", "both"});
      q.ReadChoice("expected", &s.expected, {"H", "MH", "M", "ML", "L"});
      q.Read("text", &s.text);
      s.render = ReadRender(q.Object("render"), dir);
      if (!q.Has("render")) q.Fail("render", "is missing");
      s.drawing = ReadDrawing(q.Object("drawing"), dir);
    }
    q.Finish();
    questions.push_back(std::move(s));
  }
  if (questions.empty()) r.Fail("questions", "must list at least one question");
  StudyBuildSummary summary;
  for (JsonReader c : r.Objects("controls", false)) {
    const int number = c.Integer("question", 1, 100000), repeats = c.Integer("repeats", 1, 100000);
    // 'question' is the control's own new number, 'repeats' the original's: the two are easy
    // to swap, so the messages say which is which.
    if (!numbers.insert(number).second)
      c.Fail("question", "is already a question of the study (" + std::to_string(number) +
                             ": 'question' is the control's new number, 'repeats' the number "
                             "of the question it shows again)");
    const auto it = std::find_if(questions.begin(), questions.end(), [&](const StudyQuestion& q) {
      return q.number == repeats && !q.repeats;
    });
    if (it == questions.end())
      c.Fail("repeats", "names no question of the study (" + std::to_string(repeats) +
                            ": 'repeats' is the number of the question shown again)");
    StudyQuestion copy = *it;
    copy.number = number, copy.repeats = repeats;
    questions.push_back(std::move(copy));
    c.Finish();
    ++summary.controls;
  }
  r.Finish();

  // Every crop, the renders grouped by mesh so that each is loaded and traced once.
  // The first image of each question (a rating's render, a choice's A) and the second (the
  // drawing, B); either side of a choice question may be a render.
  std::map<int, Image> render_crops, drawing_crops;
  std::map<std::pair<std::string, std::tuple<float, float, float>>,
           std::vector<std::pair<const Side*, Image*>>>
      by_mesh;
  for (const StudyQuestion& q : questions) {
    if (q.repeats) continue;
    for (const auto& [side, crops] :
         {std::pair{&q.render, &render_crops}, std::pair{&q.drawing, &drawing_crops}}) {
      Image& target = (*crops)[q.number];
      if (!side->image.empty())
        target = Crop(ReadImage(side->image), *side, path);
      else
        by_mesh[{side->mesh, {side->model_up.x, side->model_up.y, side->model_up.z}}].push_back(
            {side, &target});
    }
  }
  for (const auto& [key, group] : by_mesh) {
    View base;
    base.width = width, base.height = height, base.model_up = group.front().first->model_up;
    const Mesh mesh = LoadMeshForView(key.first, &base);
    Renderer renderer(mesh);
    ++summary.meshes_loaded;
    for (const auto& [side, target] : group) {
      View view = base;
      view.azimuth_deg = side->azimuth;
      if (side->has_elevation) view.elevation_deg = side->elevation;
      const Style style = LowerExtension(side->style) == ".json" ? LoadStyle(side->style)
                                                                 : PresetStyle(side->style);
      *target = Crop(renderer.Render(view, style).final_image, *side, path);
      ++summary.renders;
    }
  }
  for (StudyQuestion& q : questions)
    if (q.repeats)
      render_crops[q.number] = render_crops[q.repeats],
      drawing_crops[q.number] = drawing_crops[q.repeats];
  std::sort(questions.begin(), questions.end(),
            [](const StudyQuestion& a, const StudyQuestion& b) { return a.number < b.number; });

  WriteFolderAtomically(out_dir, "study build", [&](const std::string& out) {
    fs::create_directories(fs::path(out) / "pairs");
    std::string csv =
        "question,characteristic,scope,render,drawing,expected,text,repeats,scale,low_label,"
        "high_label,kind,condition_a,condition_b\n";
    const std::string scale_cells = std::to_string(scale_lo) + ".." + std::to_string(scale_hi) +
                                    "," + CsvField(low_label) + "," + CsvField(high_label);
    std::vector<cv::Mat> rows;
    int sheet_width = 0;
    for (const StudyQuestion& q : questions) {
      const std::string n = std::to_string(q.number);
      const bool choice = q.kind == "choice";
      WriteImage(
          render_crops.at(q.number),
          (fs::path(out) / "pairs" / ("q" + n + (choice ? "_a" : "_render") + ".png")).string());
      WriteImage(
          drawing_crops.at(q.number),
          (fs::path(out) / "pairs" / ("q" + n + (choice ? "_b" : "_drawing") + ".png")).string());
      auto source_name = [](const Side& side) {
        return !side.image.empty() ? fs::path(side.image).stem().string()
               : side.mesh.empty() ? std::string("default")
                                   : fs::path(side.mesh).stem().string();
      };
      csv += n + "," + (choice ? "" : q.characteristic) + "," + CsvField(q.scope) + "," +
             CsvField(source_name(q.render)) + "," + CsvField(source_name(q.drawing)) + "," +
             q.expected + "," + CsvField(q.text) + "," +
             (q.repeats ? std::to_string(q.repeats) : std::string()) + "," + scale_cells + "," +
             q.kind + "," + CsvField(q.render.condition) + "," + CsvField(q.drawing.condition) +
             "\n";
      rows.push_back(SheetRow(q, render_crops.at(q.number), drawing_crops.at(q.number)));
      sheet_width = std::max(sheet_width, rows.back().cols);
    }
    for (cv::Mat& row : rows)
      cv::copyMakeBorder(row, row, 0, 6, 0, sheet_width - row.cols, cv::BORDER_CONSTANT,
                         cv::Scalar(255, 255, 255));
    cv::Mat sheet;
    cv::vconcat(rows, sheet);
    WriteMat(sheet, (fs::path(out) / "contact_sheet.png").string());
    WriteTextAtomically((fs::path(out) / "questions.csv").string(), csv);
    if (!texts.empty())
      WriteTextAtomically((fs::path(out) / "texts.json").string(), texts.dump(2) + "\n");
    WriteProvenance(out, "study build", "campelo study build " + path + " -o " + out_dir, {path});
  });
  summary.questions = int(questions.size());
  return summary;
}

}  // namespace campelo
