// glTF 2.0 / GLB input: files built here byte by byte (a GLB is a 12-byte header, a JSON chunk
// and a binary chunk), checked against the counts, transforms and windings they were built with,
// and broken in the ways a lying file can be.
#include <gtest/gtest.h>

#include <cstring>
#include <glm/gtc/constants.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/scene/mesh_io.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

using nlohmann::json;
using testing::TempDir;
using testing::WriteFile;

// The unit cube [0,1]³: 8 corners, 12 outward-wound triangles.
const float kCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kCubeTriangles[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                   {0, 1, 5}, {0, 5, 4}, {2, 3, 7}, {2, 7, 6},
                                   {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};

struct Glb {
  json doc;
  std::string bin;
  // Appends raw bytes as a buffer view (4-byte aligned) and returns its index.
  int AddView(const std::string& bytes) {
    while (bin.size() % 4) bin.push_back('\0');
    doc["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}});
    bin += bytes;
    return int(doc["bufferViews"].size()) - 1;
  }
  int AddAccessor(int view, int component, size_t count, const std::string& type) {
    doc["accessors"].push_back(
        {{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}});
    return int(doc["accessors"].size()) - 1;
  }
  std::string Bytes() {
    doc["asset"] = {{"version", "2.0"}};
    doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
    std::string text = doc.dump();
    while (text.size() % 4) text.push_back(' ');
    while (bin.size() % 4) bin.push_back('\0');
    auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    return "glTF" + u32(2) + u32(uint32_t(12 + 8 + text.size() + 8 + bin.size())) +
           u32(uint32_t(text.size())) + "JSON" + text + u32(uint32_t(bin.size())) +
           std::string("BIN\0", 4) + bin;
  }
};

template <typename T>
std::string Pack(const std::vector<T>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// A cube mesh with indices of the given component type (5121 u8, 5123 u16, 5125 u32).
int AddCubeMesh(Glb* glb, int index_type) {
  std::vector<float> positions(&kCorners[0][0], &kCorners[0][0] + 24);
  const int pos = glb->AddAccessor(glb->AddView(Pack(positions)), 5126, 8, "VEC3");
  std::string indices;
  for (const auto& t : kCubeTriangles)
    for (int k : t) {
      if (index_type == 5121) indices += Pack(std::vector<uint8_t>{uint8_t(k)});
      if (index_type == 5123) indices += Pack(std::vector<uint16_t>{uint16_t(k)});
      if (index_type == 5125) indices += Pack(std::vector<uint32_t>{uint32_t(k)});
    }
  const int idx = glb->AddAccessor(glb->AddView(indices), index_type, 36, "SCALAR");
  glb->doc["meshes"].push_back(
      {{"name", "cube"},
       {"primitives", json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}})}});
  return int(glb->doc["meshes"].size()) - 1;
}

// The volume enclosed, positive when the triangles wind outward (divergence theorem).
double SignedVolume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += glm::dot(glm::dvec3(m.positions[t.x]),
                  glm::cross(glm::dvec3(m.positions[t.y]), glm::dvec3(m.positions[t.z]))) /
         6.0;
  return v;
}

Mesh LoadUnwelded(const std::string& path) {
  MeshLoadOptions options;
  options.weld_tolerance = -1;  // the file's own vertices, for counting
  return LoadMesh(path, options);
}

TEST(Gltf, EachIndexWidthGivesTheCubeWithItsCounts) {
  TempDir dir;
  for (int type : {5121, 5123, 5125}) {
    Glb glb;
    const int mesh = AddCubeMesh(&glb, type);
    glb.doc["nodes"] = json::array({{{"mesh", mesh}}});
    glb.doc["scenes"] = json::array({{{"nodes", {0}}}});
    const std::string path = dir.File("cube" + std::to_string(type) + ".glb");
    WriteFile(path, glb.Bytes());
    const Mesh m = LoadUnwelded(path);
    EXPECT_EQ(m.positions.size(), 8u) << type;
    EXPECT_EQ(m.triangles.size(), 12u) << type;
    EXPECT_NEAR(SignedVolume(m), 1.0, 1e-6) << type;
    EXPECT_EQ(m.Edges().border_edges, 0u) << type;
  }
}

TEST(Gltf, NodeTransformsApplyDownTheHierarchyAndMirrorsKeepTheWinding) {
  Glb glb;
  const int mesh = AddCubeMesh(&glb, 5123);
  const float s = std::sqrt(0.5f);
  glb.doc["nodes"] = json::array({
      // parent: translate (10, 0, 0); child: rotate 90° about z, scale 2 → x' = -2y + 10, y' = 2x
      {{"translation", {10, 0, 0}}, {"children", {1}}},
      {{"rotation", {0, 0, s, s}}, {"scale", {2, 2, 2}}, {"mesh", mesh}},
      // a mirrored instance, by a matrix: x → -x, moved to z = 5
      {{"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}, {"mesh", mesh}},
      {{"mesh", mesh}},  // in no scene: not drawn
  });
  glb.doc["scenes"] = json::array({{{"nodes", {0, 2}}}});
  glb.doc["scene"] = 0;
  TempDir dir;
  WriteFile(dir.File("scene.glb"), glb.Bytes());
  const Mesh m = LoadUnwelded(dir.File("scene.glb"));
  ASSERT_EQ(m.positions.size(), 16u);
  ASSERT_EQ(m.triangles.size(), 24u);
  // The first instance: the corner (1, 1, 1) lands at (-2 + 10, 2, 2).
  EXPECT_NEAR(m.positions[6].x, 8.0f, 1e-5f);
  EXPECT_NEAR(m.positions[6].y, 2.0f, 1e-5f);
  EXPECT_NEAR(m.positions[6].z, 2.0f, 1e-5f);
  // The mirrored instance: (1, 1, 1) → (-1, 1, 6).
  EXPECT_NEAR(m.positions[8 + 6].x, -1.0f, 1e-6f);
  EXPECT_NEAR(m.positions[8 + 6].z, 6.0f, 1e-6f);
  // Volumes 8 (scaled ×2) and 1 (mirrored), both wound outward.
  EXPECT_NEAR(SignedVolume(m), 9.0, 1e-4);
}

TEST(Gltf, TextFileWithEmbeddedBufferAndUnindexedStripAndFan) {
  // A square as a non-indexed triangle strip and again as a fan, in a .gltf with a data: URI.
  const std::vector<float> strip = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const std::vector<float> fan = {0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  const std::string bytes = Pack(strip) + Pack(fan);
  static const char* kBase64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = uint8_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= uint8_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= uint8_t(bytes[i + 2]);
    for (int k = 0; k < 4; ++k)
      b64 += i * 4 / 3 + k < (bytes.size() * 4 + 2) / 3 ? kBase64[(v >> (18 - 6 * k)) & 63] : '=';
  }
  json doc = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", json::array({{{"byteLength", bytes.size()},
                                {"uri", "data:application/octet-stream;base64," + b64}}})},
      {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
                                   {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}}})},
      {"accessors",
       json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                    {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}}})},
      {"meshes",
       json::array(
           {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"mode", 5}},
                                         {{"attributes", {{"POSITION", 1}}}, {"mode", 6}}})}}})},
      {"nodes", json::array({{{"mesh", 0}}})},
      {"scenes", json::array({{{"nodes", {0}}}})},
  };
  TempDir dir;
  WriteFile(dir.File("square.gltf"), doc.dump(1));
  const Mesh m = LoadUnwelded(dir.File("square.gltf"));
  EXPECT_EQ(m.positions.size(), 8u);
  ASSERT_EQ(m.triangles.size(), 4u);
  // Every triangle faces +z (the strip alternates its order so that it does).
  for (const auto& t : m.triangles) {
    const glm::vec3 n =
        glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
    EXPECT_GT(n.z, 0.0f);
  }
}

TEST(Gltf, LyingFilesAreErrorsNamingTheFileAndTheProblem) {
  TempDir dir;
  auto expect_error = [&](const std::string& name, const std::string& bytes,
                          const std::string& needle) {
    const std::string path = dir.File(name);
    WriteFile(path, bytes);
    try {
      LoadMesh(path);
      ADD_FAILURE() << name << ": loaded";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << name << ": " << what;
    }
  };
  auto cube = [](auto&& change) {
    Glb glb;
    AddCubeMesh(&glb, 5123);
    glb.doc["nodes"] = json::array({{{"mesh", 0}}});
    glb.doc["scenes"] = json::array({{{"nodes", {0}}}});
    change(glb);
    return glb.Bytes();
  };
  expect_error("count.glb", cube([](Glb& g) { g.doc["accessors"][0]["count"] = 1u << 30; }),
               "more than its buffer view holds");
  expect_error("index.glb",
               cube([](Glb& g) { g.bin[g.doc["bufferViews"][1]["byteOffset"].get<size_t>()] = 9; }),
               "out of range");
  expect_error("view.glb", cube([](Glb& g) { g.doc["bufferViews"][0]["byteLength"] = 1u << 30; }),
               "");
  expect_error("cycle.glb", cube([](Glb& g) { g.doc["nodes"][0]["children"] = {0}; }), "");
  expect_error("nonode.glb", cube([](Glb& g) { g.doc["scenes"][0]["nodes"] = {7}; }), "");
  expect_error("halfbyte.glb", cube([](Glb& g) { g.doc["accessors"][0]["componentType"] = 5121; }),
               "POSITION must be float VEC3");
  expect_error("nan.glb", cube([](Glb& g) {
                 const float nan = std::nanf("");
                 std::memcpy(&g.bin[4], &nan, 4);
               }),
               "non-finite");
  expect_error("points.glb", cube([](Glb& g) { g.doc["meshes"][0]["primitives"][0]["mode"] = 0; }),
               "no triangles");
  expect_error("truncated.glb", cube([](Glb&) {}).substr(0, 60), "not a valid glTF");
  expect_error("text.gltf", "{\"asset\": {\"version\": 2.0}, \"meshes\": \"many\"",
               "not a valid glTF");
  expect_error("missing.gltf",
               json({{"asset", {{"version", "2.0"}}},
                     {"buffers", json::array({{{"byteLength", 12}, {"uri", "no-such.bin"}}})}})
                   .dump(),
               "not a valid glTF");
  expect_error("folder.gltf",
               json({{"asset", {{"version", "2.0"}}},
                     {"buffers", json::array({{{"byteLength", 12}, {"uri", "."}}})}})
                   .dump(),
               "not a valid glTF");
}

}  // namespace
}  // namespace campelo
