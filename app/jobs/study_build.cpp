#include "app/jobs/study_build.h"

#include <campelo/style.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "core/csv.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/json_reader.h"
#include "core/mat_image.h"
#include "core/provenance.h"
#include "render/frame/renderer.h"
#include "render/view/camera.h"
#include "render/view/view.h"

namespace campelo {
namespace fs = std::filesystem;

namespace {

struct Side {
  std::string mesh, image, style = "campelo";  // render side: mesh (may be empty) or image
  glm::vec3 model_up{0, 1, 0};
  float azimuth = 0, elevation = 0;
  bool has_elevation = false;
  std::optional<std::array<double, 4>> crop;
  std::string where;  // the crop's dotted key, for messages
};

struct StudyQuestion {
  int number = 0;
  std::string characteristic = "both", scope, expected, text;
  Side render, drawing;
  int repeats = 0;  // > 0: a control showing that question's pair again
};

void RequireFile(JsonReader& r, const char* key, const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) r.Fail(key, "names '" + path + "', which does not exist");
}

Side ReadRender(JsonReader r, const std::string& dir) {
  Side s;
  s.where = r.Where("crop");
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
  std::string label = "q" + std::to_string(q.number) + "  " + q.characteristic;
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

}  // namespace

StudyBuildSummary BuildStudy(const std::string& path, const std::string& out_dir) {
  CheckOutputDir(out_dir);
  CheckReplaceableReportDir(out_dir, "study build");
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
  for (JsonReader q : r.Objects("questions", true)) {
    StudyQuestion s;
    s.number = q.Integer("question", 1, 100000);
    if (!numbers.insert(s.number).second)
      q.Fail("question", "repeats question " + std::to_string(s.number));
    q.ReadChoice("characteristic", &s.characteristic, {"lines", "illumination", "both"});
    q.Read("scope", &s.scope);
    q.ReadChoice("expected", &s.expected, {"H", "MH", "M", "ML", "L"});
    q.Read("text", &s.text);
    s.render = ReadRender(q.Object("render"), dir);
    if (!q.Has("render")) q.Fail("render", "is missing");
    s.drawing = ReadDrawing(q.Object("drawing"), dir);
    q.Finish();
    questions.push_back(std::move(s));
  }
  if (questions.empty()) r.Fail("questions", "must list at least one question");
  StudyBuildSummary summary;
  for (JsonReader c : r.Objects("controls", false)) {
    const int number = c.Integer("question", 1, 100000), repeats = c.Integer("repeats", 1, 100000);
    if (!numbers.insert(number).second) c.Fail("question", "is already a question of the study");
    const auto it = std::find_if(questions.begin(), questions.end(), [&](const StudyQuestion& q) {
      return q.number == repeats && !q.repeats;
    });
    if (it == questions.end()) c.Fail("repeats", "names no question of the study");
    StudyQuestion copy = *it;
    copy.number = number, copy.repeats = repeats;
    questions.push_back(std::move(copy));
    c.Finish();
    ++summary.controls;
  }
  r.Finish();

  // Every crop, the renders grouped by mesh so that each is loaded and traced once.
  std::map<int, Image> render_crops, drawing_crops;
  std::map<std::pair<std::string, std::tuple<float, float, float>>,
           std::vector<const StudyQuestion*>>
      by_mesh;
  for (const StudyQuestion& q : questions) {
    if (q.repeats) continue;
    drawing_crops[q.number] = Crop(ReadImage(q.drawing.image), q.drawing, path);
    if (!q.render.image.empty())
      render_crops[q.number] = Crop(ReadImage(q.render.image), q.render, path);
    else
      by_mesh[{q.render.mesh, {q.render.model_up.x, q.render.model_up.y, q.render.model_up.z}}]
          .push_back(&q);
  }
  for (const auto& [key, group] : by_mesh) {
    View base;
    base.width = width, base.height = height, base.model_up = group.front()->render.model_up;
    const Mesh mesh = LoadMeshForView(key.first, &base);
    Renderer renderer(mesh);
    ++summary.meshes_loaded;
    for (const StudyQuestion* q : group) {
      View view = base;
      view.azimuth_deg = q->render.azimuth;
      if (q->render.has_elevation) view.elevation_deg = q->render.elevation;
      const Style style = LowerExtension(q->render.style) == ".json" ? LoadStyle(q->render.style)
                                                                     : PresetStyle(q->render.style);
      render_crops[q->number] = Crop(renderer.Render(view, style).final_image, q->render, path);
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
        "high_label\n";
    const std::string scale_cells = std::to_string(scale_lo) + ".." + std::to_string(scale_hi) +
                                    "," + CsvField(low_label) + "," + CsvField(high_label);
    std::vector<cv::Mat> rows;
    int sheet_width = 0;
    for (const StudyQuestion& q : questions) {
      const std::string n = std::to_string(q.number);
      WriteImage(render_crops.at(q.number),
                 (fs::path(out) / "pairs" / ("q" + n + "_render.png")).string());
      WriteImage(drawing_crops.at(q.number),
                 (fs::path(out) / "pairs" / ("q" + n + "_drawing.png")).string());
      const std::string render_name =
          !q.render.image.empty() ? fs::path(q.render.image).stem().string()
          : q.render.mesh.empty() ? "default"
                                  : fs::path(q.render.mesh).stem().string();
      csv += n + "," + q.characteristic + "," + CsvField(q.scope) + "," + CsvField(render_name) +
             "," + CsvField(fs::path(q.drawing.image).stem().string()) + "," + q.expected + "," +
             CsvField(q.text) + "," + (q.repeats ? std::to_string(q.repeats) : std::string()) +
             "," + scale_cells + "\n";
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
