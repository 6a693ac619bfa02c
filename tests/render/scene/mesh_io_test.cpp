// Mesh readers: formats, topology counts, the shared scans, bad input.
#include "render/scene/mesh_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/file_util.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

using testing::TempDir;
using testing::WriteFile;

std::string Binary(const void* data, size_t size) {
  return std::string(static_cast<const char*>(data), size);
}

template <typename T>
std::string Bytes(T value, bool big_endian) {
  std::string s = Binary(&value, sizeof(T));
  if (big_endian) std::reverse(s.begin(), s.end());
  return s;
}

// A unit square as two triangles, written as a PLY quad face (tests the fan triangulation).
std::string SquarePly(const std::string& format, bool big_endian) {
  std::string header =
      "ply\nformat " + format +
      " 1.0\ncomment unit square\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int "
      "vertex_indices\nelement extra 1\nproperty double foo\nend_header\n";
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  if (format == "ascii") {
    return header + "0 0 0 255\n1 0 0 255\n1 1 0 255\n0 1 0 255\n4 0 1 2 3\n3.5\n";
  }
  std::string body;
  for (const auto& p : v) {
    for (float c : p) body += Bytes(c, big_endian);
    body += char(255);
  }
  body += char(4);
  for (int32_t i : {0, 1, 2, 3}) body += Bytes(i, big_endian);
  body += Bytes(3.5, big_endian);
  return header + body;
}

TEST(MeshIo, PlyAsciiAndBinaryBothEndiansAgree) {
  TempDir dir;
  for (auto [format, big] :
       {std::pair{"ascii", false}, {"binary_little_endian", false}, {"binary_big_endian", true}}) {
    const std::string path = dir.File(std::string(format) + ".ply");
    WriteFile(path, SquarePly(format, big));
    const Mesh mesh = LoadMesh(path);
    ASSERT_EQ(mesh.positions.size(), 4u) << format;
    ASSERT_EQ(mesh.triangles.size(), 2u) << format;
    EXPECT_EQ(mesh.positions[2], glm::vec3(1, 1, 0)) << format;
    const MeshStats stats = ComputeMeshStats(mesh);
    EXPECT_EQ(stats.border_edges, 4u) << format;
    EXPECT_EQ(stats.edges, 5u) << format;
  }
}

// Each bad input fails with a message naming the file and the problem.
void ExpectError(const std::string& path, const std::string& needle) {
  try {
    LoadMesh(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << "expected '" << needle << "' in: " << what;
  }
}

// The binary reader's fast paths (fixed-size vertex rows, index-only face rows) and its general
// reader agree with the ASCII reading of the same mesh, for every layout and byte order.
TEST(MeshIo, PlyBinaryLayoutsAgreeWithAscii) {
  TempDir dir;
  // A quad and a triangle over five vertices with awkward coordinates.
  const double v[5][3] = {{0.1, -2.5, 3e-3}, {1.25, 0, 7}, {1, 1.5, -0.75}, {0, 1, 2}, {2, 2, 2}};
  const std::vector<std::vector<uint32_t>> faces = {{0, 1, 2, 3}, {1, 4, 2}};
  std::string ascii_body;
  for (const auto& p : v)
    ascii_body +=
        std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  for (const auto& f : faces) {
    ascii_body += std::to_string(f.size());
    for (uint32_t i : f) ascii_body += " " + std::to_string(i);
    ascii_body += "\n";
  }
  const std::string vertex_d = "property double x\nproperty double y\nproperty double z\n";
  WriteFile(dir.File("ascii.ply"), "ply\nformat ascii 1.0\nelement vertex 5\n" + vertex_d +
                                       "element face 2\nproperty list uchar int vertex_indices\n"
                                       "end_header\n" +
                                       ascii_body);
  const Mesh expected = LoadMesh(dir.File("ascii.ply"));
  ASSERT_EQ(expected.triangles.size(), 3u);
  struct Layout {
    const char* name;
    bool doubles, extra_vertex_property, extra_face_property, big;
  };
  for (const Layout& l : {Layout{"floats", false, false, false, false},
                          Layout{"doubles-big", true, false, false, true},
                          Layout{"normals-first", false, true, false, false},
                          Layout{"face-flags-big", false, true, true, true}}) {
    std::string header = "ply\nformat " +
                         std::string(l.big ? "binary_big_endian" : "binary_little_endian") +
                         " 1.0\nelement vertex 5\n";
    if (l.extra_vertex_property) header += "property float nx\nproperty uchar quality\n";
    const std::string type = l.doubles ? "double" : "float";
    for (const char* axis : {"x", "y", "z"}) header += "property " + type + " " + axis + "\n";
    header += "element face 2\nproperty list uchar uint vertex_indices\n";
    if (l.extra_face_property) header += "property ushort flags\n";
    header += "end_header\n";
    std::string body;
    for (const auto& p : v) {
      if (l.extra_vertex_property) body += Bytes(0.5f, l.big) + char(7);
      for (double c : p) body += l.doubles ? Bytes(c, l.big) : Bytes(float(c), l.big);
    }
    for (const auto& f : faces) {
      body += char(f.size());
      for (uint32_t i : f) body += Bytes(i, l.big);
      if (l.extra_face_property) body += Bytes(uint16_t(3), l.big);
    }
    const std::string path = dir.File(std::string(l.name) + ".ply");
    WriteFile(path, header + body);
    const Mesh got = LoadMesh(path);
    ASSERT_EQ(got.positions.size(), expected.positions.size()) << l.name;
    for (size_t i = 0; i < got.positions.size(); ++i)
      EXPECT_EQ(got.positions[i], expected.positions[i]) << l.name << " vertex " << i;
    EXPECT_EQ(got.triangles, expected.triangles) << l.name;
    // Cut anywhere in the body: an error naming the end of the file, never a crash.
    for (size_t cut : {size_t(1), size_t(10), body.size() / 2, body.size() - 1}) {
      WriteFile(path, header + body.substr(0, body.size() - cut));
      ExpectError(path, "unexpected end of file");
    }
    // An index past the declared vertices.
    std::string bad = body;
    bad.replace(bad.size() - (l.extra_face_property ? 6 : 4), 4, Bytes(uint32_t(9), l.big));
    WriteFile(path, header + bad);
    ExpectError(path, "vertex index 9 is out of range");
  }
}

TEST(MeshIo, PlyTristripsRestartAlternateAndDropDegenerates) {
  TempDir dir;
  // Strip 0 1 2 3 gives (0,1,2) and (2,1,3); "-1" restarts; 4 4 5 is degenerate (dropped).
  const std::string path = dir.File("strip.ply");
  WriteFile(path,
            "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty "
            "float z\n"
            "element tristrips 1\nproperty list int int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 0 0\n2 1 0\n"
            "8 0 1 2 3 -1 4 4 5\n");
  const Mesh mesh = LoadMesh(path);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(mesh.triangles[1],
            glm::uvec3(2, 1, 3));  // odd triangle flipped: same winding as the first
  EXPECT_EQ(mesh.degenerate_dropped, 1u);
  // Both triangles face the same way (+z).
  EXPECT_GT(mesh.FaceNormals()[0].z, 0.9f);
  EXPECT_GT(mesh.FaceNormals()[1].z, 0.9f);
}

TEST(MeshIo, ObjFormsNegativeIndicesAndPolygons) {
  TempDir dir;
  const std::string path = dir.File("quad.obj");
  WriteFile(path,
            "# comment\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
            "f 1/1/1 2/1/1 3/1/1\nf -4//1 -2//1 -1//1\nf 1/1 3/1 4/1 2/1\n");
  // As parsed (no weld, no clean-up): the quad's fan repeats the second triangle.
  MeshLoadOptions raw;
  raw.weld_tolerance = -1;
  const Mesh mesh = LoadMesh(path, raw);
  EXPECT_EQ(mesh.positions.size(), 4u);
  ASSERT_EQ(mesh.triangles.size(), 4u);
  EXPECT_EQ(mesh.triangles[1], glm::uvec3(0, 2, 3));
  // Loaded as usual, the repeat is dropped and counted; its mirror would stay.
  const Mesh cleaned = LoadMesh(path);
  EXPECT_EQ(cleaned.triangles.size(), 3u);
  EXPECT_EQ(cleaned.degenerate_dropped, 1u);
  WriteFile(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 2 3 1\nf 1 3 2\n");
  const Mesh sheet = LoadMesh(path);
  EXPECT_EQ(sheet.triangles.size(), 2u);  // 2 3 1 repeats 1 2 3; 1 3 2 is its back
}

// A vertex no face uses, however far, is dropped and counted: it used to frame the view on
// nothing, or abort the ray tracer at 1e38.
TEST(MeshIo, UnreferencedVerticesAreDroppedWhateverTheirReach) {
  TempDir dir;
  const std::string path = dir.File("stray.obj");
  WriteFile(path, "v 1e38 0 0\nv 0 0 0\nv 1 0 0\nv -1e12 5 5\nv 0 1 0\nf 2 3 5\n");
  const Mesh mesh = LoadMesh(path);
  ASSERT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.unreferenced_dropped, 2u);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.positions[mesh.triangles[0].x], glm::vec3(0, 0, 0));
  EXPECT_EQ(mesh.positions[mesh.triangles[0].y], glm::vec3(1, 0, 0));
  EXPECT_EQ(mesh.positions[mesh.triangles[0].z], glm::vec3(0, 1, 0));
  EXPECT_EQ(ComputeMeshStats(mesh).bbox.hi, glm::vec3(1, 1, 0));
  EXPECT_EQ(ComputeMeshStats(mesh).unreferenced_dropped, 2u);
  // A copy keeps the count.
  const Mesh copy = mesh;
  EXPECT_EQ(copy.unreferenced_dropped, 2u);
}

TEST(MeshIo, StlAsciiAndBinaryWeldCorners) {
  TempDir dir;
  const std::string ascii = dir.File("a.stl");
  WriteFile(ascii,
            "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 "
            "0\nendloop\nendfacet\n"
            "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 "
            "0\nendloop\nendfacet\nendsolid t\n");
  Mesh a = LoadMesh(ascii);
  EXPECT_EQ(a.positions.size(), 4u);
  EXPECT_EQ(a.triangles.size(), 2u);
  EXPECT_EQ(ComputeMeshStats(a).border_edges, 4u);

  std::string bin(80, ' ');
  const uint32_t n = 2;
  bin += Binary(&n, 4);
  const float tris[2][4][3] = {{{0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}},
                               {{0, 0, 1}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
  for (const auto& t : tris) {
    bin += Binary(t, sizeof(t));
    bin += std::string(2, '\0');
  }
  const std::string binary = dir.File("b.stl");
  WriteFile(binary, bin);
  Mesh b = LoadMesh(binary);
  EXPECT_EQ(b.positions.size(), 4u);
  EXPECT_EQ(b.triangles.size(), 2u);
}

TEST(MeshIo, BadInputsNameFileAndProblem) {
  TempDir dir;
  ExpectError(dir.File("missing.ply"), "no such file");

  const std::string full = SquarePly("binary_little_endian", false);
  WriteFile(dir.File("truncated.ply"), full.substr(0, full.size() - 20));
  ExpectError(dir.File("truncated.ply"), "unexpected end of file at byte");

  std::string lying = full;
  lying.replace(lying.find("element vertex 4"), 16, "element vertex 9");
  WriteFile(dir.File("lying.ply"), lying);
  ExpectError(dir.File("lying.ply"), "unexpected end of file");

  WriteFile(dir.File("noend.ply"), "ply\nformat ascii 1.0\nelement vertex 1\n");
  ExpectError(dir.File("noend.ply"), "end_header");

  WriteFile(dir.File("token.obj"), "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n");
  ExpectError(dir.File("token.obj"), "line 2: 'zero' is not a number");

  WriteFile(dir.File("range.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  ExpectError(dir.File("range.obj"), "line 4: vertex index 7 is out of range");

  WriteFile(dir.File("nan.obj"), "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  ExpectError(dir.File("nan.obj"), "non-finite");

  WriteFile(dir.File("empty.obj"), "v 0 0 0\nv 1 0 0\n");
  ExpectError(dir.File("empty.obj"), "no triangles");

  // STL numbers are decimal (no hexadecimal) and -0 is the same corner as 0.
  const std::string facet_head = "solid t\nfacet normal 0 0 1\nouter loop\n";
  WriteFile(dir.File("hex.stl"), facet_head +
                                     "vertex 0 0 0\nvertex 0x10 0 0\nvertex 0 1 0\nendloop\n"
                                     "endfacet\nendsolid t\n");
  ExpectError(dir.File("hex.stl"), "'0x10' is not a number");
  WriteFile(dir.File("zero.stl"),
            facet_head +
                "vertex -0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 "
                "1\nouter loop\nvertex 0 0 0\nvertex 0 -1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                "endsolid t\n");
  EXPECT_EQ(LoadMesh(dir.File("zero.stl")).positions.size(), 4u);

  // Outside the renderer's working range: refused before Embree sees it (it asserts on such
  // bounds) and before any stage can stall.
  const std::string tetra = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  WriteFile(dir.File("point.obj"), "v 2 2 2\nv 2 2 2\nv 2 2 2\nv 2 2 2\n" + tetra);
  ExpectError(dir.File("point.obj"), "the mesh has no extent");
  WriteFile(dir.File("tiny.obj"), "v 0 0 0\nv 1e-25 0 0\nv 0 1e-25 0\nv 0 0 1e-25\n" + tetra);
  ExpectError(dir.File("tiny.obj"), "1e-25 across; it must be at least 1e-6");
  WriteFile(dir.File("huge.obj"), "v 0 0 0\nv 1e19 0 0\nv 0 1 0\nv 0 0 1\n" + tetra);
  ExpectError(dir.File("huge.obj"), "coordinates must lie within ±1e9");
  WriteFile(dir.File("far.obj"),
            "v 1e8 0 0\nv 100000000.01 0 0\nv 1e8 0.01 0\nv 1e8 0 0.01\n" + tetra);
  ExpectError(dir.File("far.obj"), "too small to draw in float precision");

  WriteFile(dir.File("range.ply"),
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
            "float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 "
            "0\n3 0 1 5\n");
  ExpectError(dir.File("range.ply"), "vertex index 5 is out of range");

  WriteFile(dir.File("nan.ply"),
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
            "float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 nan 0\n0 "
            "1 0\n3 0 1 2\n");
  ExpectError(dir.File("nan.ply"), "vertex 1 has a non-finite coordinate");

  WriteFile(dir.File("short.stl"), std::string(84, '\0').replace(80, 1, "\x05"));
  ExpectError(dir.File("short.stl"), "declares 5 triangles");

  WriteFile(dir.File("mesh.xyz"), "1 2 3\n");
  ExpectError(dir.File("mesh.xyz"), "unsupported mesh format");
}

TEST(MeshIo, SharedModelsLoadWithDeclaredCounts) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  const Mesh igea = LoadMesh(testing::SharedPath("models/igea.ply"));
  EXPECT_EQ(igea.positions.size(), 134345u);
  EXPECT_EQ(igea.triangles.size(), 268686u);
  const Mesh nefertiti = LoadMesh(testing::SharedPath("models/nefertiti.obj"));
  EXPECT_EQ(nefertiti.positions.size(), 49971u);
  EXPECT_EQ(nefertiti.triangles.size(), 99938u);
  const Mesh bunny = LoadMesh(testing::SharedPath("models/stanford-bunny.obj"));
  // The bunny's file holds 1,113 vertices no face uses (the scan's stray points).
  EXPECT_EQ(bunny.positions.size() + bunny.unreferenced_dropped, 35947u);
  EXPECT_EQ(bunny.unreferenced_dropped, 1113u);
  EXPECT_EQ(bunny.triangles.size(), 69451u);
  // Property: every loaded edge has one or two faces, and a closed scan has no border.
  for (const Mesh* m : {&igea, &nefertiti, &bunny}) {
    const MeshStats s = ComputeMeshStats(*m);
    EXPECT_EQ(s.non_manifold_edges, 0u);
    EXPECT_GT(s.edges, s.triangles);
    for (int k = 0; k < 3; ++k) EXPECT_LT(s.bbox.lo[k], s.bbox.hi[k]);
  }
  EXPECT_EQ(ComputeMeshStats(igea).border_edges, 0u);
}

TEST(MeshIo, WritersRoundTripEachFormatTheExtensionNames) {
  TempDir dir;
  // Coordinates that need every digit of a float (a text format must not round them).
  WriteFile(dir.File("q.obj"), "v 0 0 0\nv 1.1 0 0\nv 1 0.123456789 0\nv 0 1 1e-7\nf 1 2 3 4\n");
  const Mesh a = LoadMesh(dir.File("q.obj"));
  for (const char* name : {"out.ply", "out.obj", "out.stl", "OUT.OBJ"}) {
    SCOPED_TRACE(name);
    WriteMesh(a, dir.File(name));
    const Mesh b = LoadMesh(dir.File(name));
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    // STL stores corners, so compare triangles by their corner positions.
    for (size_t t = 0; t < a.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(a.positions[a.triangles[t][k]], b.positions[b.triangles[t][k]]);
  }
  // The first bytes say which format was written.
  EXPECT_EQ(ReadWholeFile(dir.File("out.ply")).substr(0, 4), "ply\n");
  EXPECT_EQ(ReadWholeFile(dir.File("out.obj")).substr(0, 1), "#");
  EXPECT_EQ(ReadWholeFile(dir.File("out.stl")).substr(0, 6), "binary");
}

TEST(MeshIo, WriterRefusesAnExtensionItCannotWrite) {
  TempDir dir;
  WriteFile(dir.File("t.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const Mesh m = LoadMesh(dir.File("t.obj"));
  for (const char* name : {"out.off", "out", "out.glb"}) {
    SCOPED_TRACE(name);
    EXPECT_THROW(WriteMesh(m, dir.File(name)), InputError);
    EXPECT_FALSE(std::filesystem::exists(dir.File(name)));
  }
}

}  // namespace
}  // namespace campelo
