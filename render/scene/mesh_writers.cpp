// Mesh writers for PLY (binary little-endian, the PLY 1.0 spec), Wavefront OBJ and binary STL.
// Each builds the file in memory and writes it atomically, so an interrupted write leaves
// nothing behind.
#include <charconv>
#include <cstring>

#include "core/error.h"
#include "core/file_util.h"
#include "render/scene/mesh_io.h"

namespace campelo {
namespace {

char* Put(char* p, const void* data, size_t bytes) {
  std::memcpy(p, data, bytes);
  return p + bytes;
}

void AppendFloat(std::string* out, float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out->append(buf, r.ptr);
}

}  // namespace

void CheckMeshOutputPath(const std::string& path) {
  CheckOutputFile(path);
  const std::string ext = LowerExtension(path);
  if (ext != ".ply" && ext != ".obj" && ext != ".stl")
    throw FileError(path, "cannot write mesh format '" + ext + "' (use .ply, .obj or .stl)");
}

void WriteMesh(const Mesh& mesh, const std::string& path) {
  CheckMeshOutputPath(path);
  const std::string ext = LowerExtension(path);
  if (ext == ".obj") return WriteObj(mesh, path);
  if (ext == ".stl") return WriteStl(mesh, path);
  WritePly(mesh, path);
}

void WritePly(const Mesh& mesh, const std::string& path) {
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment written by campelo\nelement vertex " +
      std::to_string(mesh.positions.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
      std::to_string(mesh.triangles.size()) +
      "\nproperty list uchar int vertex_indices\nend_header\n";
  const size_t header = out.size();
  out.resize(header + mesh.positions.size() * 12 + mesh.triangles.size() * 13);
  char* p = out.data() + header;
  for (const glm::vec3& v : mesh.positions) p = Put(p, &v, 12);
  for (const glm::uvec3& t : mesh.triangles) {
    *p++ = 3;
    const int32_t idx[3] = {int32_t(t.x), int32_t(t.y), int32_t(t.z)};
    p = Put(p, idx, 12);
  }
  WriteTextAtomically(path, out);
}

void WriteObj(const Mesh& mesh, const std::string& path) {
  std::string out = "# written by campelo\n";
  out.reserve(mesh.positions.size() * 36 + mesh.triangles.size() * 24);
  for (const glm::vec3& v : mesh.positions) {
    out += "v ";
    AppendFloat(&out, v.x);
    out += ' ';
    AppendFloat(&out, v.y);
    out += ' ';
    AppendFloat(&out, v.z);
    out += '\n';
  }
  for (const glm::uvec3& t : mesh.triangles)  // OBJ indices start at 1
    out += "f " + std::to_string(t.x + 1) + ' ' + std::to_string(t.y + 1) + ' ' +
           std::to_string(t.z + 1) + '\n';
  WriteTextAtomically(path, out);
}

void WriteStl(const Mesh& mesh, const std::string& path) {
  // Binary STL: an 80-byte header, a uint32 count, then per triangle the facet normal, three
  // corners (float32 each) and a 2-byte attribute count.
  std::string out(84 + mesh.triangles.size() * 50, '\0');
  std::memcpy(out.data(), "binary STL written by campelo", 29);
  const uint32_t count = uint32_t(mesh.triangles.size());
  char* p = Put(out.data() + 80, &count, 4);
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    const glm::vec3 normal = len > 0 ? n / len : glm::vec3(0);
    p = Put(p, &normal, 12);
    p = Put(p, &a, 12);
    p = Put(p, &b, 12);
    p = Put(p, &c, 12);
    p += 2;
  }
  WriteTextAtomically(path, out);
}

}  // namespace campelo
