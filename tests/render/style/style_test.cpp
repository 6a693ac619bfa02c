// The style file (the calibrate/ → render/ contract): defaults round-trip, presets, and every
// unknown key or out-of-range value is an error naming the key.
#include <campelo/style.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "render/style/style_schema.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

using nlohmann::json;

std::string ErrorOf(const json& j) {
  try {
    StyleFromJson(j, "style.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Style, DefaultsRoundTripThroughJson) {
  for (const char* preset : kPresetNames) {
    const Style a = PresetStyle(preset);
    const json dumped = StyleToJson(a);
    const Style b = StyleFromJson(dumped, "roundtrip");
    EXPECT_EQ(StyleToJson(b), dumped) << preset;
  }
}

// The renames of 0.2 break nothing: the `paper` preset is `section3`, and the §3.4 shading model
// once written "campelo" is "section3"; files, flags and Python with the old names read as before.
TEST(Style, OldPresetAndShadingModelNamesStillRead) {
  EXPECT_EQ(CanonicalPresetName("paper"), "section3");
  const Style old_name = PresetStyle("paper"), new_name = PresetStyle("section3");
  EXPECT_EQ(old_name.name, "section3");
  EXPECT_EQ(StyleToJson(old_name), StyleToJson(new_name));
  EXPECT_EQ(new_name.shading.model, ShadingModel::kSection3);
  EXPECT_EQ(StyleToJson(new_name)["shading"]["model"], "section3");
  const Style from_file = StyleFromJson({{"preset", "paper"}}, "old.json");
  EXPECT_EQ(StyleToJson(from_file), StyleToJson(new_name));
  const Style old_model = StyleFromJson({{"shading", {{"model", "campelo"}}}}, "old.json");
  EXPECT_EQ(old_model.shading.model, ShadingModel::kSection3);
  EXPECT_NE(ErrorOf({{"preset", "papyrus"}}).find("section3"), std::string::npos);
}

// A matched or tuned style may sit on a range's end; written with the shortest decimal of the
// float (0.1f as "0.1", a double just below 0.1f), it must read back.
TEST(Style, EveryScalarKeyAtEitherEndOfItsRangeRoundTrips) {
  for (const StyleKey& key : StyleKeys()) {
    if (!key.IsScalar() || key.kind == StyleKeyKind::kBool) continue;
    for (const double end : {key.lo, key.hi}) {
      Style style = PresetStyle("campelo");
      SetStyleScalar(&style, key, end, "test");
      if (!style.IsValid(nullptr)) continue;  // a rule between keys (dark above light)
      const json dumped = StyleToJson(style);
      Style back;
      ASSERT_NO_THROW(back = StyleFromJson(dumped, "roundtrip")) << key.key << " = " << end;
      EXPECT_EQ(GetStyleScalar(back, key), GetStyleScalar(style, key)) << key.key;
    }
  }
}

TEST(Style, PaperDefaultsFollowThePaper) {
  const Style s = PresetStyle("campelo");
  EXPECT_FLOAT_EQ(s.lines.geometry_weight, 0.3f);
  EXPECT_FLOAT_EQ(s.lines.normal_depth_weight, 0.7f);
  EXPECT_FLOAT_EQ(s.lines.brightness_dark, 0.4f);
  EXPECT_FLOAT_EQ(s.lines.brightness_light, 0.8f);
  EXPECT_FLOAT_EQ(s.shading.ambient_brightness, 0.55f);
  EXPECT_FLOAT_EQ(s.shadows.map_scale, 2.0f);
  // §3.4.1's light, 45° above the horizontal (the camera's x–z plane) from the upper left, in
  // the preset that renders §3 as written; the campelo preset takes the drawings' light, from
  // the upper front-left, so that a face's planes are lit.
  const glm::vec3 d = glm::normalize(PresetStyle("section3").light.direction);
  EXPECT_NEAR(glm::degrees(std::asin(d.y)), 45.0f, 0.01f);
  EXPECT_LT(d.x, 0.0f);
  const glm::vec3 drawing = glm::normalize(s.light.direction);
  EXPECT_LT(drawing.x, 0.0f);
  EXPECT_GT(drawing.y, 0.0f);
  EXPECT_GT(drawing.z, std::abs(drawing.x));  // more from the front than from the side
}

TEST(Style, UnknownKeysAreErrorsNamingTheKey) {
  EXPECT_NE(ErrorOf({{"lines", {{"widht_px", 2}}}}).find("unknown style key 'lines.widht_px'"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"colour", 1}}).find("unknown style key 'colour'"), std::string::npos);
  EXPECT_NE(ErrorOf({{"shadows", {{"pcf", 2}}}}).find("'shadows.pcf'"), std::string::npos);
}

TEST(Style, OutOfRangeAndWrongTypesAreErrors) {
  EXPECT_NE(ErrorOf({{"lines", {{"brightness_dark", 1.5}}}}).find("'lines.brightness_dark'"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"shadows", {{"pcf_radius", -1}}}}).find("'shadows.pcf_radius'"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"shadows", {{"pcf_radius", 1.5}}}}).find("must be an integer"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"paper", {{"color", {1, 2}}}}}).find("'paper.color'"), std::string::npos);
  EXPECT_NE(ErrorOf({{"light", {{"direction", {0, 0, 0}}}}}).find("zero vector"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"shading", {{"model", "gouraud"}}}}).find("'shading.model'"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"preset", "cubist"}}).find("unknown preset"), std::string::npos);
  EXPECT_NE(ErrorOf({{"lines", {{"brightness_dark", 0.9}}}}).find("must not exceed"),
            std::string::npos);
}

TEST(Style, PresetKeyPicksTheBaseAndKeysOverride) {
  const Style s = StyleFromJson({{"preset", "toon"}, {"lines", {{"width_px", 2.0}}}}, "s");
  EXPECT_EQ(s.shading.model, ShadingModel::kToon);
  EXPECT_FLOAT_EQ(s.lines.width_px, 2.0f);
  // Paper colour without an explicit background: the background follows the paper.
  const Style p = StyleFromJson({{"paper", {{"color", {0.2, 0.3, 0.4}}}}}, "s");
  EXPECT_EQ(p.paper.background, glm::vec3(0.2f, 0.3f, 0.4f));
}

TEST(Style, LoadStyleReportsFileProblems) {
  testing::TempDir dir;
  testing::WriteFile(dir.File("bad.json"), "{ not json");
  EXPECT_THROW(LoadStyle(dir.File("bad.json")), InputError);
  EXPECT_THROW(LoadStyle(dir.File("missing.json")), InputError);
  SaveStyle(PresetStyle("toon"), dir.File("toon.json"));
  EXPECT_EQ(LoadStyle(dir.File("toon.json")).shading.model, ShadingModel::kToon);
}

}  // namespace
}  // namespace campelo

#include "core/sha256.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

TEST(Sha256, KnownAnswersAndFilesReadInBlocks) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // A file longer than the 1 MiB read block digests as its bytes do.
  testing::TempDir dir;
  std::string bytes(3 * (1 << 20) + 17, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = char((i * 2654435761u) >> 13);
  testing::WriteFile(dir.File("big.bin"), bytes);
  EXPECT_EQ(FileSha256Hex(dir.File("big.bin")), Sha256Hex(bytes));
  EXPECT_THROW(FileSha256Hex(dir.File("missing.bin")), InputError);
}

}  // namespace
}  // namespace campelo
