// Known answers for welding (a patch mesh whose seams repeat their vertices, as a teapot's
// Bézier patches do) and for crease-aware shading normals (a welded cube's faces shade flat,
// a sphere stays smooth), and properties over the shared scans.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/file_util.h"
#include "render/frame/view_choice.h"
#include "render/gbuffer/gbuffer.h"
#include "render/gbuffer/ray_scene.h"
#include "render/lines/object_lines.h"
#include "render/scene/crease_normals.h"
#include "render/scene/mesh_io.h"
#include "render/scene/mesh_weld.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

// A dome z = 1 - x² - y² over [-1, 1]², made of 2×2 patches of n×n quads, each patch with its
// own copy of its boundary vertices (a patch export). `jitter` moves each copy of a seam vertex
// by a tiny amount, as patches evaluated separately do.
Mesh PatchDome(int n, float jitter) {
  Mesh mesh;
  for (int py = 0; py < 2; ++py)
    for (int px = 0; px < 2; ++px) {
      const uint32_t base = uint32_t(mesh.positions.size());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          const float x = -1.0f + float(px) + float(i) / n, y = -1.0f + float(py) + float(j) / n;
          const float e = jitter * float((px * 2 + py + i + j) % 3 - 1);
          mesh.positions.push_back({x + e, y - e, 1.0f - x * x - y * y});
        }
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const uint32_t a = base + uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1),
                         d = c + 1;
          mesh.triangles.push_back({a, b, d});
          mesh.triangles.push_back({a, d, c});
        }
    }
  return mesh;
}

TEST(Weld, PatchSeamsAreNotBorders) {
  const int n = 8;
  Mesh mesh = PatchDome(n, 1e-7f);
  // Unwelded, every patch is an island: 4 × 4n border edges.
  EXPECT_EQ(mesh.Edges().border_edges, size_t(16 * n));
  const WeldResult r = WeldVertices(&mesh, 1e-5f);
  EXPECT_EQ(r.merged_vertices, size_t(4 * (n + 1) * (n + 1) - (2 * n + 1) * (2 * n + 1)));
  EXPECT_EQ(r.collapsed_triangles, 0u);
  EXPECT_EQ(mesh.positions.size(), size_t((2 * n + 1) * (2 * n + 1)));
  // Welded, only the outer rim is a border, and no edge is shared by more than two faces.
  EXPECT_EQ(mesh.Edges().border_edges, size_t(8 * n));
  EXPECT_EQ(mesh.Edges().non_manifold_edges, 0u);
  // Seen from above, no border line crosses the dome's interior.
  Camera camera;
  camera.eye = {0, 0, 5};
  camera.target = {0, 0, 0};
  camera.width = camera.height = 64;
  FeatureEdgeFinder finder(mesh);
  std::vector<FeatureEdge> features;
  finder.Find(camera, LineStyle{}, &features);
  size_t borders = 0;
  for (const FeatureEdge& e : features) {
    if (e.kind != LineKind::kBorder) continue;
    const glm::uvec2 edge = EdgeVertices(mesh, mesh.Edges().edges[e.edge]);
    const glm::vec3 mid = 0.5f * (mesh.positions[edge.x] + mesh.positions[edge.y]);
    EXPECT_GT(std::max(std::abs(mid.x), std::abs(mid.y)), 0.99f) << mid.x << "," << mid.y;
    ++borders;
  }
  EXPECT_EQ(borders, size_t(8 * n));
}

TEST(Weld, ToleranceIsRespectedAndExactDuplicatesAlwaysMerge) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0.002f}, {1, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {3, 5, 4}};
  Mesh exact = mesh;
  EXPECT_EQ(WeldVertices(&exact, 0.0f).merged_vertices, 1u);  // vertex 3 = vertex 1
  Mesh close = mesh;
  EXPECT_EQ(WeldVertices(&close, 0.001f).merged_vertices, 1u);  // 0.002 apart: kept apart
  Mesh wide = mesh;
  EXPECT_EQ(WeldVertices(&wide, 0.003f).merged_vertices, 2u);
  EXPECT_EQ(wide.triangles[1], glm::uvec3(1, 3, 2));  // order of kept vertices unchanged
  // A weld that collapses a triangle drops it and counts it.
  Mesh sliver;
  sliver.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1e-4f, 0}, {0, 1, 0}};
  sliver.triangles = {{0, 1, 2}, {0, 1, 3}};
  const WeldResult r = WeldVertices(&sliver, 1e-3f);
  EXPECT_EQ(r.collapsed_triangles, 1u);
  EXPECT_EQ(sliver.triangles.size(), 1u);
  EXPECT_EQ(sliver.degenerate_dropped, 1u);
}

// The documented rule, by brute force: each vertex merges into the lowest-numbered earlier vertex
// within the tolerance that was itself kept. Points are clustered across cell boundaries.
TEST(Weld, MatchesTheRuleByBruteForce) {
  std::mt19937 random(11);
  for (float tolerance : {0.0f, 1e-3f, 0.05f}) {
    Mesh mesh;
    std::uniform_real_distribution<float> coarse(-1.0f, 1.0f), jitter(-0.03f, 0.03f);
    for (int c = 0; c < 60; ++c) {
      const glm::vec3 centre(std::round(coarse(random) * 20) / 20, coarse(random), coarse(random));
      for (int k = 0; k < 5; ++k)
        mesh.positions.push_back(
            k == 4 ? centre
                   : centre + glm::vec3(jitter(random), jitter(random), jitter(random)) * float(k));
    }
    mesh.positions.push_back(mesh.positions[3]);  // an exact duplicate, far from its twin
    for (uint32_t i = 0; i + 2 < mesh.positions.size(); i += 3)
      mesh.triangles.push_back({i, i + 1, i + 2});
    const size_t n = mesh.positions.size();
    std::vector<uint32_t> keep(n);
    for (uint32_t i = 0; i < n; ++i) {
      keep[i] = i;
      for (uint32_t j = 0; j < i; ++j) {
        const glm::dvec3 d = glm::dvec3(mesh.positions[i]) - glm::dvec3(mesh.positions[j]);
        if (keep[j] == j && glm::dot(d, d) <= double(tolerance) * tolerance) {
          keep[i] = j;
          break;
        }
      }
    }
    std::vector<glm::vec3> kept;
    for (uint32_t i = 0; i < n; ++i)
      if (keep[i] == i) kept.push_back(mesh.positions[i]);
    Mesh welded = mesh;
    const WeldResult r = WeldVertices(&welded, tolerance);
    EXPECT_EQ(r.merged_vertices, n - kept.size()) << tolerance;
    if (r.merged_vertices) {
      EXPECT_EQ(welded.positions, kept) << tolerance;
    }
  }
}

TEST(Weld, LoadMeshWeldsByDefaultAndCanBeToldNotTo) {
  testing::TempDir dir;
  const Mesh dome = PatchDome(4, 0.0f);
  WriteObj(dome, dir.File("dome.obj"));
  const Mesh welded = LoadMesh(dir.File("dome.obj"));
  EXPECT_EQ(welded.Edges().border_edges, size_t(8 * 4));
  EXPECT_GT(welded.welded_vertices, 0u);
  MeshLoadOptions none;
  none.weld_tolerance = -1;
  EXPECT_EQ(LoadMesh(dir.File("dome.obj"), none).Edges().border_edges, size_t(16 * 4));
  // A stray unreferenced vertex far away changes neither the tolerance nor the result.
  testing::WriteFile(dir.File("stray.obj"),
                     "v 3e38 0 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nf 2 3 4\nf 3 5 4\n");
  const Mesh stray = LoadMesh(dir.File("stray.obj"));
  EXPECT_EQ(stray.triangles.size(), 1u);  // the second triangle repeats vertex 3 once welded
  EXPECT_EQ(stray.welded_vertices, 1u);
}

TEST(Weld, APatchMeshLoadsWeldedAndKeepsItsFrontView) {
  // The teapot case end to end: a patch mesh through the OBJ reader, welded on load, then the
  // default view. The dome is the same from every side (Z up), so the front is kept.
  testing::TempDir dir;
  WriteObj(PatchDome(6, 1e-7f), dir.File("patches.obj"));
  const Mesh mesh = LoadMesh(dir.File("patches.obj"));
  EXPECT_EQ(mesh.Edges().border_edges, size_t(8 * 6));
  Renderer renderer(mesh);
  View view;
  view.model_up = {0, 0, 1};
  EXPECT_TRUE(ChooseAutoView(renderer, view).front_kept);
}

TEST(Weld, TheSharedScansHaveNothingToWeld) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  for (const char* name :
       {"models/igea.ply", "models/nefertiti.obj", "models/stanford-bunny.obj"}) {
    SCOPED_TRACE(name);
    MeshLoadOptions none;
    none.weld_tolerance = -1;
    const Mesh raw = LoadMesh(testing::SharedPath(name), none);
    const Mesh welded = LoadMesh(testing::SharedPath(name));
    EXPECT_EQ(welded.welded_vertices, 0u);
    EXPECT_EQ(welded.triangles.size(), raw.triangles.size());
    EXPECT_EQ(welded.Edges().border_edges, raw.Edges().border_edges);
  }
}

TEST(CreaseNormals, AWeldedCubeShadesFlatAndASphereSmooth) {
  const Mesh cube = MakeBox({-1, -1, -1}, {1, 1, 1});
  ASSERT_EQ(cube.positions.size(), 8u);  // every corner shared by three faces
  const CreaseNormals& creases = cube.Creases(60.0f);
  EXPECT_EQ(creases.crease_vertices(), 8u);
  const std::vector<glm::vec3>& fn = cube.FaceNormals();
  for (uint32_t f = 0; f < cube.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(glm::dot(creases.Corner(cube.triangles[f], f, k), fn[f]), 1.0f, 1e-6f)
          << f << " " << k;
  // Through the G-buffer: every pixel of the cube has one of the six axis normals (the old
  // averaging gave 54.7° normals near the corners: bright and dark blotches along the rims).
  RayScene scene(cube);
  Camera camera;
  camera.eye = {3, 2.5f, 4};
  camera.target = {0, 0, 0};
  camera.width = camera.height = 96;
  const GBuffer g = RenderGBuffer(scene, cube, camera, 60.0f);
  int covered = 0;
  for (size_t i = 0; i < g.normal.size(); ++i) {
    if (g.prim[i] == kNoFace) continue;
    ++covered;
    const glm::vec3 a = glm::abs(g.normal[i]);
    EXPECT_NEAR(std::max({a.x, a.y, a.z}), 1.0f, 1e-5f);
  }
  EXPECT_GT(covered, 1000);
  // Past 90°, the cube's faces smooth together: corners take the vertex normal.
  const CreaseNormals& smooth = cube.Creases(120.0f);
  EXPECT_EQ(smooth.crease_vertices(), 0u);
  EXPECT_NEAR(std::abs(smooth.Corner(cube.triangles[0], 0, 0).x), 1.0f / std::sqrt(3.0f), 1e-5f);
  // A sphere has no crease at 60°.
  const Mesh sphere = MakeSphere({0, 0, 0}, 1.0f, 24, 48);
  EXPECT_EQ(sphere.Creases(60.0f).crease_vertices(), 0u);
}

TEST(CreaseNormals, TheSharedScansAreNearlyCreaseFree) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  // Property: a scan is mostly smooth at the default crease angle, so the corner normals stay
  // a small cost: under 10% crease vertices (Igea 0.2%, the bunny 0.8%, the coarser Nefertiti
  // with its crown's rims 4.9%).
  for (const char* name :
       {"models/igea.ply", "models/nefertiti.obj", "models/stanford-bunny.obj"}) {
    SCOPED_TRACE(name);
    const Mesh mesh = LoadMesh(testing::SharedPath(name));
    EXPECT_LT(mesh.Creases(60.0f).crease_vertices(), mesh.positions.size() / 10);
  }
}

// The crease vertices by their definition, every pair of faces around every vertex compared.
size_t BruteForceCreaseVertices(const Mesh& mesh, float crease_angle_deg) {
  const std::vector<glm::vec3>& fn = mesh.FaceNormals();
  const float cos_crease = std::cos(glm::radians(crease_angle_deg));
  std::vector<std::vector<uint32_t>> faces(mesh.positions.size());
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f)
    if (fn[f] != glm::vec3(0.0f))
      for (int k = 0; k < 3; ++k) faces[mesh.triangles[f][k]].push_back(f);
  size_t count = 0;
  for (const std::vector<uint32_t>& around : faces) {
    bool crease = false;
    for (size_t i = 0; i < around.size() && !crease; ++i)
      for (size_t j = i + 1; j < around.size() && !crease; ++j)
        crease = glm::dot(fn[around[i]], fn[around[j]]) < cos_crease;
    count += crease;
  }
  return count;
}

TEST(CreaseNormals, CreaseVerticesMatchTheirDefinitionByBruteForce) {
  std::vector<std::pair<std::string, Mesh>> meshes = {{"default scene", MakeDefaultScene()},
                                                      {"sphere", MakeSphere({}, 1.0f, 12, 24)}};
  if (testing::SharedAvailable())
    for (const char* name : {"models/igea.ply", "models/nefertiti.obj"})
      meshes.emplace_back(name, LoadMesh(testing::SharedPath(name)));
  for (const auto& [name, mesh] : meshes)
    for (float angle : {5.0f, 20.0f, 40.0f, 60.0f, 120.0f}) {
      const size_t expected = BruteForceCreaseVertices(mesh, angle);
      EXPECT_EQ(CreaseNormals(mesh, angle).crease_vertices(), expected) << name << " at " << angle;
    }
}

}  // namespace
}  // namespace campelo
