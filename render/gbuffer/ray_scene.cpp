#include "render/gbuffer/ray_scene.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtx/component_wise.hpp>
#include <stdexcept>
#include <string>

namespace campelo {

struct RayScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  glm::vec3 centre{0.0f};  // the canonical frame: p' = (p − centre) × scale
  float scale = 1.0f;
  bool shares_positions = false;  // Embree reads the mesh's positions in place
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

void ThrowOnError(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("Embree error ") + std::to_string(int(error)) + " in " +
                             what);
  }
}

constexpr int kPacket = 4;  // 4×4 pixels per rtcIntersect16 packet
// Extents Embree is given in the mesh's own units; outside them, the canonical frame.
constexpr float kTameExtentMin = 1e-2f, kTameExtentMax = 1e4f;

}  // namespace

RayScene::RayScene(const Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("Embree: cannot create a device");
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // The indices are the mesh's own (the mesh outlives the scene, as the renderer's does): an
  // index buffer needs no padding and no change of frame, so Embree reads it in place.
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                             mesh.triangles.data(), 0, sizeof(glm::uvec3), mesh.triangles.size());
  // Embree sees the mesh in a canonical frame (centred, about 1 across) unless its own units are
  // already tame: its traversal asserts on bounds it cannot represent (extents of 1e-25 or
  // 1e19). Rays are mapped in and hit distances back out.
  const Bounds3& bounds = mesh.Bounds();
  const float extent = glm::compMax(bounds.Extent());
  const float offset = glm::compMax(glm::abs(bounds.Center()));
  const bool tame = extent >= kTameExtentMin && extent <= kTameExtentMax && offset <= 8 * extent;
  // In its own frame the mesh's positions serve as the vertex buffer, when a spare element of
  // capacity lets Embree's 16-byte loads read past the last vertex (the readers reserve it):
  // 12 B per vertex saved, 100 MB on a 17M-triangle scan.
  if (tame && mesh.positions.capacity() > mesh.positions.size()) {
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               mesh.positions.data(), 0, sizeof(glm::vec3), mesh.positions.size());
    ThrowOnError(impl_->device, "buffer allocation");
    impl_->shares_positions = true;
  } else {
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.positions.size()));
    ThrowOnError(impl_->device, "buffer allocation");
    if (!tame) {
      impl_->centre = bounds.Center();
      impl_->scale = extent > 0.0f && std::isfinite(extent) ? 1.0f / extent : 1.0f;
    }
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const glm::vec3 p = (mesh.positions[i] - impl_->centre) * impl_->scale;
      vertices[3 * i] = p.x, vertices[3 * i + 1] = p.y, vertices[3 * i + 2] = p.z;
    }
  }
  rtcCommitGeometry(geometry);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_MEDIUM);
  // Robust mode keeps the triangle test watertight: without it a ray through a shared vertex can
  // slip between triangles and hit the back of the model (a speck of a line inside a surface).
  // Compact mode stores leaves as indices into the vertex buffer rather than copies of the
  // triangles: on a 1M-triangle scan the BVH took 62 B per triangle without it and 37 B with
  // it. Rays cost about 11% more, but a styled frame spends little of its time in them (+2% on
  // that scan), so every mesh takes it: one BVH layout at every size.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  ThrowOnError(impl_->device, "BVH build");
}

RayScene::~RayScene() = default;

bool RayScene::SharesPositions() const { return impl_->shares_positions; }

namespace {

// Traces 4×4 packets over the camera's pixels in parallel tiles; store_packet(packet, valid,
// tx, ty) receives each traced packet (valid[k]: pixel k of tile (tx, ty) lies in the image).
template <typename StorePacket>
void TracePacketsOf(RTCScene scene, glm::vec3 centre, float scale, const Camera& camera,
                    const StorePacket& store_packet) {
  const int w = camera.width, h = camera.height;
  const int tiles_x = (w + kPacket - 1) / kPacket, tiles_y = (h + kPacket - 1) / kPacket;
  const CameraFrame frame = camera.Frame();
  tbb::parallel_for(
      tbb::blocked_range2d<int>(0, tiles_y, 0, tiles_x), [&](const tbb::blocked_range2d<int>& r) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        alignas(64) RTCRayHit16 packet;
        alignas(64) int valid[16];
        for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty) {
          for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx) {
            for (int k = 0; k < 16; ++k) {
              const int x = tx * kPacket + k % kPacket, y = ty * kPacket + k / kPacket;
              valid[k] = (x < w && y < h) ? -1 : 0;
              const Ray ray = frame.PrimaryRay(float(x) + 0.5f, float(y) + 0.5f);
              const glm::vec3 origin = (ray.origin - centre) * scale;
              packet.ray.org_x[k] = origin.x;
              packet.ray.org_y[k] = origin.y;
              packet.ray.org_z[k] = origin.z;
              packet.ray.dir_x[k] = ray.direction.x;
              packet.ray.dir_y[k] = ray.direction.y;
              packet.ray.dir_z[k] = ray.direction.z;
              packet.ray.tnear[k] = 0.0f;
              packet.ray.tfar[k] = std::numeric_limits<float>::infinity();
              packet.ray.time[k] = 0.0f;
              packet.ray.mask[k] = 0xffffffffu;
              packet.ray.id[k] = unsigned(k);
              packet.ray.flags[k] = 0;
              packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
              packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
            }
            rtcIntersect16(valid, scene, &context, &packet);
            store_packet(packet, valid, tx, ty);
          }
        }
      });
}

// As TracePacketsOf; store(i, hit, packet, k) receives every pixel i, hit or miss.
template <typename Store>
void TracePackets(RTCScene scene, glm::vec3 centre, float scale, const Camera& camera,
                  const Store& store) {
  const int w = camera.width;
  TracePacketsOf(scene, centre, scale, camera,
                 [&](const RTCRayHit16& packet, const int* valid, int tx, int ty) {
                   for (int k = 0; k < 16; ++k) {
                     if (!valid[k]) continue;
                     const int x = tx * kPacket + k % kPacket, y = ty * kPacket + k / kPacket;
                     store(size_t(y) * w + x, packet.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID,
                           packet, k);
                   }
                 });
}

}  // namespace

void RayScene::TraceCamera(const Camera& camera, std::vector<RayHit>* hits) const {
  hits->resize(size_t(camera.width) * camera.height);
  RayHit* out = hits->data();
  const float to_world = 1.0f / impl_->scale;
  TracePackets(impl_->scene, impl_->centre, impl_->scale, camera,
               [out, to_world](size_t i, bool hit, const RTCRayHit16& p, int k) {
                 out[i] =
                     hit ? RayHit{p.ray.tfar[k] * to_world, p.hit.primID[k], p.hit.u[k], p.hit.v[k]}
                         : RayHit{};
               });
}

void RayScene::TraceCamera(const Camera& camera,
                           const std::function<void(const PacketHits&)>& sink) const {
  const float to_world = 1.0f / impl_->scale;
  TracePacketsOf(impl_->scene, impl_->centre, impl_->scale, camera,
                 [&](const RTCRayHit16& packet, const int* valid, int tx, int ty) {
                   PacketHits hits;
                   for (int k = 0; k < 16; ++k) {
                     if (!valid[k]) continue;
                     const int n = hits.count++;
                     hits.x[n] = tx * kPacket + k % kPacket, hits.y[n] = ty * kPacket + k / kPacket;
                     const bool hit = packet.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
                     hits.t[n] = hit ? packet.ray.tfar[k] * to_world
                                     : std::numeric_limits<float>::infinity();
                     hits.u[n] = hit ? packet.hit.u[k] : 0.0f;
                     hits.v[n] = hit ? packet.hit.v[k] : 0.0f;
                     hits.prim[n] = hit ? packet.hit.primID[k] : kNoFace;
                   }
                   sink(hits);
                 });
}

void RayScene::TraceDepth(const Camera& camera, float near, float step,
                          std::vector<uint16_t>* depth) const {
  depth->resize(size_t(camera.width) * camera.height);
  uint16_t* out = depth->data();
  const float to_world = 1.0f / impl_->scale, inv_step = 1.0f / step;
  TracePackets(impl_->scene, impl_->centre, impl_->scale, camera,
               [=](size_t i, bool hit, const RTCRayHit16& p, int k) {
                 const float q = (p.ray.tfar[k] * to_world - near) * inv_step;
                 out[i] = hit ? uint16_t(std::lround(std::clamp(q, 0.0f, 65534.0f))) : 65535;
               });
}

}  // namespace campelo
