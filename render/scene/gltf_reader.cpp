// glTF 2.0 reader, text (.gltf with external or embedded buffers) and binary (.glb), through
// tinygltf (Khronos, "glTF 2.0 Specification", §3.5 nodes and transforms, §3.6 accessors,
// §3.7.2 mesh primitives). The scene graph is flattened: every triangle primitive of every mesh
// a node of the default scene instances, its positions taken through the node's world matrix.
//
// tinygltf parses the JSON and loads the buffers; it does not check that an accessor's bytes lie
// inside its buffer, nor that the node graph is a forest, so both are checked here before a byte
// is read. Images are not decoded (the renderer uses no textures), and external files are read
// only when they are regular files inside the glTF file's folder.
#include <tiny_gltf.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/file_util.h"
#include "core/limits.h"
#include "render/scene/mesh_builder.h"
#include "render/scene/mesh_readers.h"

namespace campelo {
namespace {

// Deeper than any real scene graph; a deeper one is a cycle or an attack on the stack.
constexpr int kMaxNodeDepth = 256;

bool IsRegularFile(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string SamePath(const std::string& path, void*) { return path; }  // no "~" expansion

// The glTF's own folder: external buffers are read only from inside it (its subfolders too),
// links followed, so a file from elsewhere cannot make campelo read /etc/passwd or ../secret.
struct GltfFolder {
  std::filesystem::path root;
  bool Holds(const std::string& path) const {
    std::error_code ec;
    const std::filesystem::path real = std::filesystem::canonical(path, ec);
    if (ec) return false;
    const std::filesystem::path rel = real.lexically_relative(root);
    return !rel.empty() && *rel.begin() != "..";
  }
};

bool ReadRegularFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  if (!IsRegularFile(path, nullptr)) {
    *err = "'" + path + "' is not a regular file";
    return false;
  }
  if (!static_cast<const GltfFolder*>(user)->Holds(path)) {
    *err = "'" + path +
           "' lies outside the glTF file's folder (external buffers are read only "
           "from beside the file)";
    return false;
  }
  try {
    const std::string data = ReadWholeFile(path);
    out->assign(data.begin(), data.end());
    return true;
  } catch (const std::exception& e) {
    *err = e.what();
    return false;
  }
}

bool RefuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "campelo does not write glTF files";
  return false;
}

// Keeps an image's bytes undecoded: the renderer draws no textures.
bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

size_t ComponentSize(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

class GltfFlattener {
 public:
  GltfFlattener(const std::string& path, const tinygltf::Model& model)
      : path_(path), model_(model), builder_(path) {}

  Mesh Flatten() {
    if (model_.scenes.empty()) {
      // No scene: the file is a library of meshes, each drawn where it was modelled.
      for (size_t m = 0; m < model_.meshes.size(); ++m) AddMesh(int(m), glm::dmat4(1.0));
    } else {
      const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (size_t(scene) >= model_.scenes.size())
        Fail("'scene' " + std::to_string(scene) + " does not exist");
      std::vector<uint8_t> on_path(model_.nodes.size(), 0);
      // Counted first: a DAG of nodes instancing each other multiplies its triangles (10^5
      // cubes from 765 bytes) before a single one is built.
      std::vector<double> subtree(model_.nodes.size(), -1.0);
      double total = 0;
      for (int node : model_.scenes[scene].nodes) total += TrianglesUnder(node, 0, &subtree);
      CheckTriangleCount(path_, total);
      for (int node : model_.scenes[scene].nodes) AddNode(node, glm::dmat4(1.0), 0, &on_path);
    }
    if (triangle_primitives_ == 0)
      Fail("no triangles: the scene instances no mesh with a triangle primitive");
    return builder_.Finish();
  }

 private:
  [[noreturn]] void Fail(const std::string& why) const { throw FileError(path_, why); }

  void CheckFinite(double v, const std::string& what) const {
    if (!std::isfinite(v)) Fail("a node's " + what + " is not finite");
  }

  glm::dmat4 LocalMatrix(const tinygltf::Node& node) const {
    for (double v : node.matrix) CheckFinite(v, "matrix");
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major
    if (!node.matrix.empty()) Fail("node '" + node.name + "': a matrix has 16 numbers");
    for (double v : node.translation) CheckFinite(v, "translation");
    for (double v : node.rotation) CheckFinite(v, "rotation");
    for (double v : node.scale) CheckFinite(v, "scale");
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3)
      m = glm::translate(m,
                         glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {  // glTF stores x, y, z, w
      const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      m *= glm::mat4_cast(glm::normalize(q));
    }
    if (node.scale.size() == 3)
      m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
  }

  // The triangles a node's subtree instances (memoised: a node shared by many parents is
  // counted once per parent, not walked once per path). Saturates far above any limit.
  double TrianglesUnder(int index, int depth, std::vector<double>* memo) const {
    if (index < 0 || size_t(index) >= model_.nodes.size() || depth > kMaxNodeDepth)
      return 0;  // AddNode names the problem
    double& known = (*memo)[size_t(index)];
    if (known >= 0) return known;
    known = 0;  // a cycle counts nothing here; AddNode refuses it
    const tinygltf::Node& node = model_.nodes[size_t(index)];
    double count = 0;
    if (node.mesh >= 0 && size_t(node.mesh) < model_.meshes.size())
      for (const tinygltf::Primitive& primitive : model_.meshes[size_t(node.mesh)].primitives) {
        const int a = primitive.indices >= 0                   ? primitive.indices
                      : primitive.attributes.count("POSITION") ? primitive.attributes.at("POSITION")
                                                               : -1;
        if (a >= 0 && size_t(a) < model_.accessors.size())
          count += double(model_.accessors[size_t(a)].count) / 3.0;
      }
    for (int child : node.children) count += TrianglesUnder(child, depth + 1, memo);
    return known = std::min(count, 1e30);
  }

  void AddNode(int index, const glm::dmat4& parent, int depth, std::vector<uint8_t>* on_path) {
    if (index < 0 || size_t(index) >= model_.nodes.size())
      Fail("node " + std::to_string(index) + " does not exist");
    if ((*on_path)[index]) Fail("node " + std::to_string(index) + " is its own ancestor (a cycle)");
    if (depth > kMaxNodeDepth)
      Fail("the node hierarchy is deeper than " + std::to_string(kMaxNodeDepth));
    const tinygltf::Node& node = model_.nodes[index];
    const glm::dmat4 world = parent * LocalMatrix(node);
    (*on_path)[index] = 1;
    if (node.mesh >= 0) AddMesh(node.mesh, world);
    for (int child : node.children) AddNode(child, world, depth + 1, on_path);
    (*on_path)[index] = 0;
  }

  // The bytes of element i of an accessor, after checking the whole accessor lies in its buffer.
  struct View {
    const unsigned char* base = nullptr;
    size_t stride = 0, count = 0;
  };
  View Bytes(int accessor_index, size_t element_size, const std::string& what) const {
    if (accessor_index < 0 || size_t(accessor_index) >= model_.accessors.size())
      Fail(what + ": accessor " + std::to_string(accessor_index) + " does not exist");
    const tinygltf::Accessor& a = model_.accessors[accessor_index];
    if (a.sparse.isSparse) Fail(what + ": sparse accessors are not supported");
    if (a.bufferView < 0 || size_t(a.bufferView) >= model_.bufferViews.size())
      Fail(what + ": accessor " + std::to_string(accessor_index) + " has no buffer view");
    const tinygltf::BufferView& v = model_.bufferViews[a.bufferView];
    if (v.buffer < 0 || size_t(v.buffer) >= model_.buffers.size())
      Fail(what + ": buffer view " + std::to_string(a.bufferView) + " has no buffer");
    const std::vector<unsigned char>& data = model_.buffers[v.buffer].data;
    const size_t stride = v.byteStride ? v.byteStride : element_size;
    if (stride < element_size) Fail(what + ": byteStride is smaller than an element");
    // Every sum below is checked against sizes that fit in memory, so none can wrap.
    if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
      Fail(what + ": buffer view " + std::to_string(a.bufferView) + " runs past its buffer (" +
           std::to_string(data.size()) + " bytes)");
    if (a.count == 0) return {data.data(), stride, 0};
    if (a.byteOffset > v.byteLength || (a.count - 1) > (v.byteLength - a.byteOffset) / stride ||
        (a.count - 1) * stride + element_size > v.byteLength - a.byteOffset)
      Fail(what + ": accessor " + std::to_string(accessor_index) + " claims " +
           std::to_string(a.count) + " elements, more than its buffer view holds");
    return {data.data() + v.byteOffset + a.byteOffset, stride, a.count};
  }

  void AddMesh(int mesh_index, const glm::dmat4& world) {
    if (mesh_index < 0 || size_t(mesh_index) >= model_.meshes.size())
      Fail("mesh " + std::to_string(mesh_index) + " does not exist");
    const tinygltf::Mesh& mesh = model_.meshes[mesh_index];
    // A mirroring transform turns the winding over: keep the front faces in front.
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0;
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string what =
          "mesh " + (mesh.name.empty() ? std::to_string(mesh_index) : "'" + mesh.name + "'") +
          " primitive " + std::to_string(p);
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          mode != TINYGLTF_MODE_TRIANGLE_FAN)
        continue;  // points and lines have no surface to draw
      ++triangle_primitives_;
      const auto position = prim.attributes.find("POSITION");
      if (position == prim.attributes.end()) Fail(what + ": no POSITION attribute");
      const tinygltf::Accessor* pa =
          position->second >= 0 && size_t(position->second) < model_.accessors.size()
              ? &model_.accessors[position->second]
              : nullptr;
      if (pa &&
          (pa->type != TINYGLTF_TYPE_VEC3 || pa->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT))
        Fail(what + ": POSITION must be float VEC3 (quantized positions are not supported)");
      const View pv = Bytes(position->second, 12, what + " POSITION");
      const uint32_t first = uint32_t(builder_.VertexCount());
      if (pv.count > 0xffffffffu - first) Fail(what + ": more than 2^32 vertices in all");
      for (size_t i = 0; i < pv.count; ++i) {
        float xyz[3];
        std::memcpy(xyz, pv.base + i * pv.stride, 12);
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
          Fail(what + ": vertex " + std::to_string(i) +
               " has a non-finite coordinate (NaN or inf)");
        const glm::dvec4 q = world * glm::dvec4(xyz[0], xyz[1], xyz[2], 1.0);
        builder_.AddVertex(glm::vec3(q));
      }
      std::vector<uint32_t> corners;
      if (prim.indices >= 0) {
        const tinygltf::Accessor* ia = size_t(prim.indices) < model_.accessors.size()
                                           ? &model_.accessors[prim.indices]
                                           : nullptr;
        const int type = ia ? ia->componentType : 0;
        const size_t size = ComponentSize(type);
        if (ia && (ia->type != TINYGLTF_TYPE_SCALAR || size == 0 ||
                   type == TINYGLTF_COMPONENT_TYPE_FLOAT || type == TINYGLTF_COMPONENT_TYPE_BYTE ||
                   type == TINYGLTF_COMPONENT_TYPE_SHORT))
          Fail(what + ": indices must be unsigned 8-, 16- or 32-bit scalars");
        const View iv = Bytes(prim.indices, size, what + " indices");
        corners.resize(iv.count);
        for (size_t i = 0; i < iv.count; ++i) {
          const unsigned char* b = iv.base + i * iv.stride;
          uint32_t k = 0;
          if (size == 1) k = b[0];
          if (size == 2) {
            uint16_t v;
            std::memcpy(&v, b, 2);
            k = v;
          }
          if (size == 4) std::memcpy(&k, b, 4);
          if (k >= pv.count)
            Fail(what + ": index " + std::to_string(k) + " at " + std::to_string(i) +
                 " is out of range (" + std::to_string(pv.count) + " vertices)");
          corners[i] = first + k;
        }
      } else {
        corners.resize(pv.count);
        for (size_t i = 0; i < pv.count; ++i) corners[i] = first + uint32_t(i);
      }
      auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
        if (mirrored) std::swap(b, c);
        builder_.AddTriangle(a, b, c);
      };
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (corners.size() % 3)
          Fail(what + ": " + std::to_string(corners.size()) + " corners are not whole triangles");
        for (size_t i = 0; i + 2 < corners.size(); i += 3)
          add(corners[i], corners[i + 1], corners[i + 2]);
      } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < corners.size(); ++i)
          i % 2 ? add(corners[i + 1], corners[i], corners[i + 2])
                : add(corners[i], corners[i + 1], corners[i + 2]);
      } else {
        for (size_t i = 1; i + 1 < corners.size(); ++i) add(corners[0], corners[i], corners[i + 1]);
      }
    }
  }

  const std::string& path_;
  const tinygltf::Model& model_;
  MeshBuilder builder_;
  size_t triangle_primitives_ = 0;
};

}  // namespace

Mesh ReadGltf(const std::string& path) {
  const std::string data = ReadWholeFile(path);  // names the file when it cannot be read
  if (data.size() >= 0xffffffffu) throw FileError(path, "a glTF file must be under 4 GiB");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(SkipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const std::string base = std::filesystem::path(path).parent_path().string();
  std::error_code ec;
  GltfFolder folder{std::filesystem::canonical(base.empty() ? "." : base, ec)};
  loader.SetFsCallbacks({IsRegularFile, SamePath, ReadRegularFile, RefuseWrite, &folder});
  const bool binary = data.size() >= 4 && data.compare(0, 4, "glTF") == 0;
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                              reinterpret_cast<const unsigned char*>(data.data()),
                                              unsigned(data.size()), base)
                : loader.LoadASCIIFromString(&model, &err, &warn, data.data(),
                                             unsigned(data.size()), base);
  } catch (const std::exception& e) {  // the JSON library throws on some malformed documents
    err = e.what();
  }
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw FileError(
        path, "not a valid glTF 2.0 file: " + (err.empty() ? std::string("unreadable") : err));
  }
  return GltfFlattener(path, model).Flatten();
}

}  // namespace campelo
