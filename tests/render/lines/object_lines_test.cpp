// Known answers for §3.3's lines on analytic scenes: a cube's visible edges, a sphere's
// silhouette radius, an open square's border, a hidden cube that adds nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>

#include "render/frame/renderer.h"
#include "render/lines/image_lines.h"
#include "render/media/tone_table.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

Camera LookAt(glm::vec3 eye, glm::vec3 target, int size, float ortho_height = 0.0f,
              glm::vec3 up = {0, 1, 0}) {
  Camera c;
  c.eye = eye;
  c.target = target;
  c.up = up;
  c.width = c.height = size;
  c.fov_deg = 30.0f;
  c.ortho_height = ortho_height;
  return c;
}

struct LinesOnly {
  LineSet lines;
  std::vector<FeatureEdge> features;
  GBuffer gbuffer;
};

LinesOnly TraceLines(const Mesh& mesh, const Camera& camera, const LineStyle& style = {}) {
  RayScene scene(mesh);
  LinesOnly out;
  out.gbuffer = RenderGBuffer(scene, mesh, camera, 40.0f);
  out.features = FindFeatureEdges(mesh, camera, style);
  out.lines = VisibleSegments(mesh, out.features, camera, out.gbuffer, style);
  return out;
}

// Visible length in pixels per mesh edge.
std::map<uint32_t, float> VisibleLengthByEdge(const LineSet& lines) {
  std::map<uint32_t, float> length;
  for (const LineSegment& s : lines.segments) length[s.edge] += glm::length(s.b - s.a);
  return length;
}

TEST(ObjectLines, CubeFromACornerShowsNineEdgesAndHidesThree) {
  const Mesh cube = MakeBox(glm::vec3(-0.5f), glm::vec3(0.5f));
  const Camera camera = LookAt({3.0f, 2.6f, 3.4f}, {0, 0, 0}, 512);
  const LinesOnly result = TraceLines(cube, camera);
  // The 12 cube edges are features (creases or silhouettes); face diagonals are flat.
  ASSERT_EQ(result.features.size(), 12u);
  const auto visible = VisibleLengthByEdge(result.lines);
  const EdgeTopology& topo = cube.Edges();
  int shown = 0, hidden = 0;
  for (const FeatureEdge& f : result.features) {
    const glm::uvec2 e = EdgeVertices(cube, topo.edges[f.edge]);
    const glm::vec3 a = camera.Project(cube.positions[e.x]),
                    b = camera.Project(cube.positions[e.y]);
    const float full = glm::length(glm::vec2(b) - glm::vec2(a));
    const float seen = visible.count(f.edge) ? visible.at(f.edge) : 0.0f;
    // Edges touching the far corner (-,-,-) are the hidden ones.
    const bool touches_far_corner =
        cube.positions[e.x] == glm::vec3(-0.5f) || cube.positions[e.y] == glm::vec3(-0.5f);
    if (touches_far_corner) {
      EXPECT_LT(seen, 2.5f) << "hidden edge " << f.edge << " shows " << seen << " of " << full
                            << " px";
      ++hidden;
    } else {
      EXPECT_GT(seen, 0.97f * full)
          << "visible edge " << f.edge << " shows " << seen << " of " << full << " px";
      ++shown;
    }
  }
  EXPECT_EQ(shown, 9);
  EXPECT_EQ(hidden, 3);
}

TEST(ObjectLines, SphereSilhouetteHasTheProjectedRadius) {
  const float radius = 1.0f;
  const Mesh sphere = MakeSphere(glm::vec3(0.0f), radius, 96, 192);
  const int size = 300;
  const float ortho = 3.0f;  // world units across the image: 100 px per unit
  const Camera camera = LookAt({0.3f, 0.4f, 5.0f}, {0, 0, 0}, size, ortho);
  const LinesOnly result = TraceLines(sphere, camera);
  const float expected_px = radius * size / ortho;
  ASSERT_FALSE(result.lines.segments.empty());
  double total = 0.0, sum_r = 0.0;
  const glm::vec2 center = glm::vec2(camera.Project(glm::vec3(0.0f)));
  for (const LineSegment& s : result.lines.segments) {
    EXPECT_EQ(s.kind, LineKind::kSilhouette);
    const float len = glm::length(s.b - s.a);
    const float r = glm::length(0.5f * (s.a + s.b) - center);
    EXPECT_NEAR(r, expected_px, 1.0f);
    total += len;
    sum_r += r * len;
  }
  EXPECT_NEAR(sum_r / total, expected_px, 0.5);
  EXPECT_NEAR(total, 2.0 * 3.14159265 * expected_px, 0.03 * 2.0 * 3.14159265 * expected_px);

  // The image-space pass finds the same outline: a closed ring of line pixels whose outer edge
  // is the projected radius (depth changes steeply just inside a silhouette, so the ring has
  // some width inward, never outward).
  const Image nd = NormalDepthLines(result.gbuffer, camera, 2.0f * radius, LineStyle{}, 1);
  int outer_ring = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      if (nd.At(x, y) > 0.5f) {
        const float r =
            glm::length(glm::vec2(x + 1.0f, y + 1.0f) - center);  // corner of the 2×2 block
        EXPECT_LT(r, expected_px + 1.5f);
        EXPECT_GT(r, expected_px - 6.0f);
        outer_ring += r > expected_px - 1.5f;
      }
  EXPECT_GT(outer_ring, int(2.0 * 3.14159265 * expected_px));
}

// The finder keeps the creases of the last angle asked: asked for another, it finds them again.
// Known answer on a box seen from a corner: its 12 edges meet at 90°, its face diagonals at 0°.
TEST(ObjectLines, CreasesFollowTheCreaseAngleBetweenFrames) {
  const Mesh box = MakeBox(glm::vec3(-1.0f), glm::vec3(1.0f));
  const Camera camera = LookAt({4, 3, 5}, {0, 0, 0}, 128);
  FeatureEdgeFinder finder(box);
  auto count = [](const std::vector<FeatureEdge>& features, LineKind kind) {
    return std::count_if(features.begin(), features.end(),
                         [&](const FeatureEdge& e) { return e.kind == kind; });
  };
  for (float angle : {60.0f, 95.0f, 30.0f, 60.0f}) {
    LineStyle style;
    style.crease_angle_deg = angle;
    std::vector<FeatureEdge> features;
    finder.Find(camera, style, &features);
    const std::vector<FeatureEdge> fresh = FindFeatureEdges(box, camera, style);
    ASSERT_EQ(features.size(), fresh.size()) << angle;
    for (size_t k = 0; k < fresh.size(); ++k) {
      EXPECT_EQ(features[k].edge, fresh[k].edge) << angle;
      EXPECT_EQ(features[k].kind, fresh[k].kind) << angle;
    }
    // The six silhouette edges of a corner view always; the other six only below 90°.
    EXPECT_EQ(count(features, LineKind::kSilhouette), 6) << angle;
    EXPECT_EQ(count(features, LineKind::kCrease), angle < 90.0f ? 6 : 0) << angle;
  }
}

TEST(ObjectLines, OpenSquareBorderIsFound) {
  const Mesh square = MakeGroundSquare(0.0f, 1.0f, 4);
  // Looking down at the square, which spans 2 units = 200 px of a 300 px image.
  const Camera camera = LookAt({0, 5, 0}, {0, 0, 0}, 300, 3.0f, {0, 0, -1});
  const LinesOnly result = TraceLines(square, camera);
  float border = 0.0f;
  for (const LineSegment& s : result.lines.segments) {
    EXPECT_EQ(s.kind, LineKind::kBorder);
    border += glm::length(s.b - s.a);
  }
  EXPECT_NEAR(border, 4 * 200.0f, 4.0f);
  EXPECT_EQ(square.Edges().border_edges, 16u);
}

TEST(ObjectLines, CubeHiddenBehindAnotherAddsNoLinePixel) {
  const Mesh front = MakeBox(glm::vec3(-1.0f), glm::vec3(1.0f));
  Mesh both = front;
  AppendMesh(both, MakeBox(glm::vec3(-0.3f, -0.3f, -3.0f), glm::vec3(0.3f, 0.3f, -2.4f)));
  const Camera camera = LookAt({0.5f, 0.6f, 6.0f}, {0, 0, 0}, 256);
  const Style style = PresetStyle("section3");  // §3.3 hidden-line removal
  Renderer r_front(front), r_both(both);
  const glm::vec3 light = glm::normalize(glm::vec3(-0.5f, 0.7f, 0.5f));
  const RenderPasses a = r_front.Render(camera, light, style);
  const RenderPasses b = r_both.Render(camera, light, style);
  EXPECT_EQ(a.visible_lines.segments.size(), b.visible_lines.segments.size());
  EXPECT_EQ(a.geometry_coverage.pixels, b.geometry_coverage.pixels);
  EXPECT_EQ(a.lines.pixels, b.lines.pixels);
}

// N·L made in the G-buffer's own pass is LightImage's, bit for bit, and N·L of the sphere's
// shading normal: the frame no longer reads the normals back for it.
TEST(GBuffer, LightMadeWithTheGBufferIsLightImage) {
  const glm::vec3 centre(0.1f, -0.2f, 0.3f);
  const Mesh sphere = MakeSphere(centre, 0.8f, 96, 192);
  RayScene scene(sphere);
  const Camera camera = LookAt({0.4f, 0.9f, 4.0f}, centre, 128);
  const glm::vec3 to_light(-1.0f, 2.0f, 1.5f);
  GBuffer g;
  Image light, expected;
  RenderGBuffer(scene, sphere, camera, 40.0f, &g, to_light, &light);
  LightImage(g, to_light, &expected);
  ASSERT_EQ(light.pixels.size(), expected.pixels.size());
  int covered = 0;
  for (size_t i = 0; i < light.pixels.size(); ++i) {
    ASSERT_EQ(light.pixels[i], expected.pixels[i]) << "pixel " << i;
    if (g.prim[i] == kNoFace) continue;
    ++covered;
    const glm::vec3 radial = glm::normalize(g.Position(i) - centre);
    EXPECT_NEAR(light.pixels[i], glm::dot(radial, glm::normalize(to_light)), 0.02f);
  }
  EXPECT_GT(covered, 2000);
}

// The finder skips blocks of faces and edges that all face one way (cones of normals): its
// feature edges must be eq. 1's, edge by edge and in order, as a plain pass over every face and
// edge gives them — over the shared scans, a box scene, and a sphere with a degenerate face,
// from near (inside the blocks' spheres), middle and far eyes, in perspective and orthographic.
TEST(ObjectLines, BlockCullingFindsWhatEveryEdgeWouldGive) {
  std::vector<Mesh> meshes;
  meshes.push_back(MakeDefaultScene());
  Mesh sphere = MakeSphere(glm::vec3(0.2f, 0.0f, -0.1f), 1.0f, 48, 96);
  sphere.triangles.push_back({sphere.triangles[5].x, sphere.triangles[5].x, sphere.triangles[5].y});
  meshes.push_back(std::move(sphere));
  if (testing::SharedAvailable())
    for (const char* name : {"models/igea.ply", "models/stanford-bunny.obj"})
      meshes.push_back(LoadMesh(testing::SharedPath(name)));
  LineStyle style;
  style.crease_angle_deg = 50.0f;
  size_t checked_views = 0, silhouettes = 0;
  for (const Mesh& mesh : meshes) {
    FeatureEdgeFinder finder(mesh);
    const Bounds3 bounds = mesh.Bounds();
    const glm::vec3 centre = bounds.Center();
    const float radius = bounds.Radius();
    const auto& normals = mesh.FaceNormals();
    const EdgeTopology& topo = mesh.Edges();
    const float cos_crease = std::cos(glm::radians(style.crease_angle_deg));
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    for (int view = 0; view < 12; ++view) {
      glm::vec3 direction(unit(random), unit(random), unit(random));
      direction = glm::normalize(direction + glm::vec3(0.0f, 0.0f, 1e-3f));
      const float distance = radius * std::array<float, 3>{0.3f, 1.6f, 6.0f}[view % 3];
      const float ortho = view % 4 == 3 ? 2.5f * radius : 0.0f;
      const Camera camera =
          LookAt(centre + distance * direction, centre, 64, ortho,
                 std::abs(direction.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
      // Eq. 1 face by face, as the finder computes it.
      auto front = [&](uint32_t f) {
        const glm::uvec3 t = mesh.triangles[f];
        const glm::vec3 c =
            (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0f;
        const float offset = glm::dot(normals[f], c);
        return (camera.IsOrtho() ? glm::dot(normals[f], camera.Forward())
                                 : offset - glm::dot(normals[f], camera.eye)) < 0.0f;
      };
      std::vector<std::pair<uint32_t, LineKind>> expected, found;
      for (uint32_t e = 0; e < topo.edges.size(); ++e) {
        const MeshEdge& edge = topo.edges[e];
        if (edge.f1 == kNoFace) continue;
        if (front(edge.f0()) != front(edge.f1))
          expected.push_back({e, LineKind::kSilhouette});
        else if (glm::dot(normals[edge.f0()], normals[edge.f1]) < cos_crease)
          expected.push_back({e, LineKind::kCrease});
      }
      for (uint32_t e = 0; e < topo.edges.size(); ++e)
        if (topo.edges[e].f1 == kNoFace) expected.push_back({e, LineKind::kBorder});
      std::vector<FeatureEdge> features;
      finder.Find(camera, style, &features);
      for (const FeatureEdge& f : features) found.push_back({f.edge, f.kind});
      ASSERT_EQ(found, expected) << "mesh " << &mesh - meshes.data() << " view " << view;
      for (const auto& [edge, kind] : found) silhouettes += kind == LineKind::kSilhouette;
      ++checked_views;
    }
  }
  EXPECT_GE(checked_views, 24u);
  EXPECT_GT(silhouettes, 1000u);
}

// The G-buffer keeps no hit points: it derives them from the depth and the camera. Known answer:
// every covered pixel's point lies on the sphere it hit, in perspective and orthographic views
// and in a window (a tile) of a larger sheet, and a window's points are the sheet's.
TEST(GBuffer, HitPointsFromDepthLieOnTheSurface) {
  const float radius = 0.8f;
  const Mesh sphere = MakeSphere(glm::vec3(0.1f, -0.2f, 0.3f), radius, 96, 192);
  RayScene scene(sphere);
  for (const float ortho : {0.0f, 2.4f}) {
    const Camera camera = LookAt({0.4f, 0.9f, 4.0f}, {0.1f, -0.2f, 0.3f}, 128, ortho);
    const GBuffer g = RenderGBuffer(scene, sphere, camera, 40.0f);
    int covered = 0;
    float worst = 0.0f;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        if (!g.Covered(x, y)) continue;
        ++covered;
        // A faceted sphere: its flat faces lie inside the true one by under 1e-3 of the radius.
        const float off = glm::length(g.Position(x, y) - glm::vec3(0.1f, -0.2f, 0.3f)) - radius;
        worst = std::max(worst, std::abs(off));
        // The point is on the pixel's own ray: it projects back into the pixel.
        const glm::vec3 q = camera.Project(g.Position(x, y));
        EXPECT_NEAR(q.x, x + 0.5f, 1e-2f);
        EXPECT_NEAR(q.y, y + 0.5f, 1e-2f);
      }
    EXPECT_GT(covered, 2000) << "ortho " << ortho;
    EXPECT_LT(worst, 1e-3f * radius) << "ortho " << ortho;
    // A window of the sheet sees the sheet's points.
    const Camera window = camera.Window(40, 24, 50, 60);
    const GBuffer w = RenderGBuffer(scene, sphere, window, 40.0f);
    for (int y = 0; y < w.height; ++y)
      for (int x = 0; x < w.width; ++x) {
        ASSERT_EQ(w.Covered(x, y), g.Covered(x + 40, y + 24));
        if (!w.Covered(x, y)) continue;
        const glm::vec3 a = w.Position(x, y), b = g.Position(x + 40, y + 24);
        EXPECT_LT(glm::length(a - b), 1e-5f) << x << "," << y << " ortho " << ortho;
      }
  }
}

}  // namespace
}  // namespace campelo
