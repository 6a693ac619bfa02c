// PLY reader: ascii, binary_little_endian and binary_big_endian; `face` lists of any arity
// (fan-triangulated) and `tristrips` (restart at -1, alternating winding). Unknown elements and
// properties are parsed and skipped. Errors name the file and the byte offset or line.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/file_util.h"
#include "core/format.h"
#include "core/limits.h"
#include "core/mapped_file.h"
#include "render/scene/mesh_builder.h"
#include "render/scene/mesh_readers.h"

namespace campelo {
namespace {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool ParsePlyType(const std::string& name, PlyType* type) {
  static const std::pair<const char*, PlyType> kNames[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& [n, t] : kNames) {
    if (name == n) {
      *type = t;
      return true;
    }
  }
  return false;
}

size_t PlyTypeSize(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
  PlyType value_type = PlyType::kFloat32;
};

struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { kAscii, kBinaryLittle, kBinaryBig };

// One binary value of `type` at `bytes`, byte-swapped when the file's order is not ours.
template <typename T>
T LoadScalar(const char* bytes, bool swap) {
  char b[sizeof(T)];
  std::memcpy(b, bytes, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

double LoadAs(PlyType type, const char* bytes, bool swap) {
  switch (type) {
    case PlyType::kInt8:
      return LoadScalar<int8_t>(bytes, swap);
    case PlyType::kUint8:
      return LoadScalar<uint8_t>(bytes, swap);
    case PlyType::kInt16:
      return LoadScalar<int16_t>(bytes, swap);
    case PlyType::kUint16:
      return LoadScalar<uint16_t>(bytes, swap);
    case PlyType::kInt32:
      return LoadScalar<int32_t>(bytes, swap);
    case PlyType::kUint32:
      return LoadScalar<uint32_t>(bytes, swap);
    case PlyType::kFloat32:
      return LoadScalar<float>(bytes, swap);
    case PlyType::kFloat64:
      return LoadScalar<double>(bytes, swap);
  }
  return 0.0;
}

// Which row a value belongs to, spelled out only when an error names it.
struct PlyRow {
  const std::string& element;
  size_t row;
  std::string Name() const { return "element '" + element + "' #" + std::to_string(row); }
};

// Reads values of the body, binary or ascii, with positions for error messages.
class PlyBody {
 public:
  PlyBody(const std::string& path, std::string_view data, size_t start, PlyFormat format)
      : path_(path), data_(data), pos_(start), format_(format) {}

  double Read(PlyType type, const PlyRow& what) {
    return format_ == PlyFormat::kAscii ? ReadAscii(what) : ReadBinary(type, what);
  }

  [[noreturn]] void ThrowTruncated(size_t at, const std::string& what) const {
    throw FileError(path_, "unexpected end of file at byte " + std::to_string(at) +
                               " while reading " + what +
                               " (the header declares more data than the file holds)");
  }

 private:
  double ReadBinary(PlyType type, const PlyRow& what) {
    const size_t size = PlyTypeSize(type);
    if (pos_ + size > data_.size()) ThrowTruncated(pos_, what.Name());
    const double v = LoadAs(type, data_.data() + pos_, SwapBytes());
    pos_ += size;
    return v;
  }

  double ReadAscii(const PlyRow& what) {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= data_.size()) {
      throw FileError(path_, "unexpected end of file at line " + std::to_string(line_) +
                                 " while reading " + what.Name() +
                                 " (the header declares more data than the file holds)");
    }
    size_t end = pos_;
    while (end < data_.size() && !std::isspace(static_cast<unsigned char>(data_[end]))) ++end;
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(data_.data() + pos_, data_.data() + end, value);
    if (ec != std::errc() || ptr != data_.data() + end) {
      // from_chars rejects "nan"/"inf" spellings like "-nan(ind)"; accept the common ones so
      // that the finite-coordinate check can name them.
      const std::string token(data_.substr(pos_, end - pos_));
      if (token == "nan" || token == "-nan" || token == "NaN") {
        value = std::nan("");
      } else if (token == "inf" || token == "-inf") {
        value = token[0] == '-' ? -HUGE_VAL : HUGE_VAL;
      } else {
        throw FileError(path_, "line " + std::to_string(line_) + ": '" + token +
                                   "' is not a number (reading " + what.Name() + ")");
      }
    }
    pos_ = end;
    return value;
  }

 public:
  void SetLine(size_t line) { line_ = line; }
  // What is left after the last declared element: bytes of a binary body, or the first byte of
  // a non-space character in an ASCII one (npos: none).
  size_t TrailingDataAt() const {
    if (format_ != PlyFormat::kAscii) return pos_ < data_.size() ? pos_ : std::string::npos;
    for (size_t i = pos_; i < data_.size(); ++i)
      if (!std::isspace(static_cast<unsigned char>(data_[i]))) return i;
    return std::string::npos;
  }
  size_t Size() const { return data_.size(); }
  bool Binary() const { return format_ != PlyFormat::kAscii; }
  bool SwapBytes() const {
    return (format_ == PlyFormat::kBinaryLittle) != (std::endian::native == std::endian::little);
  }
  // The binary body from the current position; Skip moves past bytes read through it.
  std::string_view Rest() const { return data_.substr(pos_); }
  size_t Position() const { return pos_; }
  void Skip(size_t bytes) { pos_ += bytes; }

 private:
  const std::string& path_;
  std::string_view data_;
  size_t pos_;
  PlyFormat format_;
  size_t line_ = 1;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  size_t body_start = 0;  // byte offset of the first body byte
  size_t lines = 0;       // header lines before end_header
};

// The header, from "ply" to "end_header": format, elements and their properties.
PlyHeader ParsePlyHeader(const std::string& path, std::string_view data) {
  if (data.compare(0, 3, "ply") != 0) throw FileError(path, "not a PLY file (no 'ply' magic)");
  const size_t header_end = data.find("end_header");
  if (header_end == std::string::npos) throw FileError(path, "PLY header has no 'end_header'");
  PlyHeader h;
  h.body_start = data.find('\n', header_end);
  if (h.body_start == std::string::npos)
    throw FileError(path, "PLY file ends right after its header");
  ++h.body_start;

  std::istringstream header{std::string(data.substr(0, header_end))};
  std::string line;
  bool have_format = false;
  while (std::getline(header, line)) {
    ++h.lines;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    auto fail = [&](const std::string& why) {
      return FileError(path, "header line " + std::to_string(h.lines) + ": " + why);
    };
    if (keyword == "format") {
      std::string name;
      words >> name;
      if (name == "ascii")
        h.format = PlyFormat::kAscii;
      else if (name == "binary_little_endian")
        h.format = PlyFormat::kBinaryLittle;
      else if (name == "binary_big_endian")
        h.format = PlyFormat::kBinaryBig;
      else
        throw fail("unknown format '" + name + "'");
      have_format = true;
    } else if (keyword == "element") {
      PlyElement element;
      long long count = -1;
      words >> element.name >> count;
      if (!words || count < 0) throw fail("element needs a name and a non-negative count");
      element.count = size_t(count);
      h.elements.push_back(element);
    } else if (keyword == "property") {
      if (h.elements.empty()) throw fail("property before any element");
      PlyProperty property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, value_type;
        words >> count_type >> value_type >> property.name;
        property.is_list = true;
        if (!ParsePlyType(count_type, &property.count_type) ||
            !ParsePlyType(value_type, &property.value_type)) {
          throw fail("unknown list type '" + count_type + " " + value_type + "'");
        }
      } else {
        words >> property.name;
        if (!ParsePlyType(type, &property.value_type)) throw fail("unknown type '" + type + "'");
      }
      h.elements.back().properties.push_back(property);
    } else if (keyword == "ply" || keyword == "comment" || keyword == "obj_info" ||
               keyword.empty()) {
      continue;
    } else {
      throw fail("unknown header keyword '" + keyword + "'");
    }
  }
  if (!have_format) throw FileError(path, "PLY header has no format line");
  return h;
}

// Triangle strips with -1 restarts: triangle k of a strip is (s[k], s[k+1], s[k+2]), every odd
// triangle flipped to keep a consistent winding.
void AddStrips(const std::vector<uint32_t>& list, MeshBuilder* builder) {
  size_t strip_start = 0;
  for (size_t k = 0; k <= list.size(); ++k) {
    if (k < list.size() && list[k] != kNoFace) continue;
    for (size_t t = strip_start; t + 2 < k; ++t) {
      if ((t - strip_start) % 2 == 0)
        builder->AddTriangle(list[t], list[t + 1], list[t + 2]);
      else
        builder->AddTriangle(list[t + 1], list[t], list[t + 2]);
    }
    strip_start = k + 1;
  }
}

// A face's vertex index past the vertices the header declares.
InputError IndexOutOfRange(const std::string& path, const PlyRow& row, double index,
                           size_t declared_vertices) {
  // A float-typed list can hold 1.5: that is no index, whatever its range.
  if (std::isfinite(index) && index != std::floor(index))
    return FileError(
        path, row.Name() + ": vertex index " + ShortestDecimal(index) + " is not a whole number");
  if (!std::isfinite(index))
    return FileError(path, row.Name() + ": vertex index " + ShortestDecimal(index) +
                               " is not a number of a vertex");
  return FileError(path, row.Name() + ": vertex index " + ShortestDecimal(index) +
                             " is out of range (the file declares " +
                             std::to_string(declared_vertices) + " vertices)");
}

// The binary vertex rows when every property is a scalar (fixed-size rows, as scanners write
// them): x, y, z decoded straight from the mapped bytes into the mesh's positions, sized once.
// The row-by-row reader below handles every other layout. False: not this layout.
bool ReadPlyVerticesFast(const PlyElement& element, PlyBody* body, MeshBuilder* builder) {
  if (!body->Binary()) return false;
  size_t row_size = 0, offset[3] = {0, 0, 0};
  PlyType type[3] = {PlyType::kFloat32, PlyType::kFloat32, PlyType::kFloat32};
  int found = 0;
  for (const PlyProperty& p : element.properties) {
    if (p.is_list) return false;
    for (int k = 0; k < 3; ++k)
      if (p.name.size() == 1 && p.name[0] == char('x' + k))
        offset[k] = row_size, type[k] = p.value_type, ++found;
    row_size += PlyTypeSize(p.value_type);
  }
  if (found != 3) return false;
  const std::string_view rest = body->Rest();
  if (element.count > rest.size() / row_size) {
    const size_t whole = rest.size() / row_size;
    body->ThrowTruncated(body->Position() + whole * row_size, PlyRow{element.name, whole}.Name());
  }
  glm::vec3* out = builder->AppendVertices(element.count);
  const bool swap = body->SwapBytes();
  const char* row = rest.data();
  const bool plain = !swap && type[0] == PlyType::kFloat32 && type[1] == PlyType::kFloat32 &&
                     type[2] == PlyType::kFloat32;
  for (size_t i = 0; i < element.count; ++i, row += row_size) {
    if (plain) {
      float v[3];
      for (int k = 0; k < 3; ++k) std::memcpy(&v[k], row + offset[k], 4);
      out[i] = glm::vec3(v[0], v[1], v[2]);
    } else {
      out[i] = glm::vec3(float(LoadAs(type[0], row + offset[0], swap)),
                         float(LoadAs(type[1], row + offset[1], swap)),
                         float(LoadAs(type[2], row + offset[2], swap)));
    }
  }
  body->Skip(element.count * row_size);
  return true;
}

// The binary face rows when the index list is their only property (integer counts and
// indices): polygons fan-triangulated straight from the mapped bytes, the triangle array
// reserved once (bounded by what the file's bytes can hold). False: not this layout.
bool ReadPlyFacesFast(const std::string& path, const PlyElement& element, size_t declared_vertices,
                      PlyBody* body, MeshBuilder* builder) {
  if (!body->Binary() || element.properties.size() != 1) return false;
  const PlyProperty& list = element.properties[0];
  if (!list.is_list || (list.name != "vertex_indices" && list.name != "vertex_index")) return false;
  const PlyType ct = list.count_type, vt = list.value_type;
  const auto integral = [](PlyType t) { return t != PlyType::kFloat32 && t != PlyType::kFloat64; };
  if (!integral(ct) || !integral(vt)) return false;
  const size_t count_size = PlyTypeSize(ct), index_size = PlyTypeSize(vt);
  const std::string_view rest = body->Rest();
  const bool swap = body->SwapBytes();
  builder->ReserveTriangles(std::min(element.count, rest.size() / (count_size + 3 * index_size)));
  std::vector<uint32_t> polygon;
  size_t at = 0;
  for (size_t row = 0; row < element.count; ++row) {
    if (at + count_size > rest.size())
      body->ThrowTruncated(body->Position() + at, PlyRow{element.name, row}.Name());
    const double n = LoadAs(ct, rest.data() + at, swap);
    at += count_size;
    if (n < 0 || n * index_size > double(rest.size() - at)) {
      if (n >= 0)
        body->ThrowTruncated(body->Position() + rest.size(), PlyRow{element.name, row}.Name());
      throw FileError(
          path, PlyRow{element.name, row}.Name() + ": invalid list length " + std::to_string(n));
    }
    polygon.resize(size_t(n));
    for (size_t k = 0; k < polygon.size(); ++k, at += index_size) {
      const double v = LoadAs(vt, rest.data() + at, swap);
      if (v < 0 || v >= double(declared_vertices) || v != std::floor(v))
        throw IndexOutOfRange(path, PlyRow{element.name, row}, v, declared_vertices);
      polygon[k] = uint32_t(v);
    }
    builder->AddPolygon(polygon.data(), polygon.size());
  }
  body->Skip(at);
  return true;
}

// One element's rows: vertices become positions, face and tristrips lists become triangles,
// anything else is read past.
void ReadPlyElement(const std::string& path, const PlyElement& element, size_t declared_vertices,
                    PlyBody* body, MeshBuilder* builder) {
  const bool is_vertex = element.name == "vertex";
  const bool is_face = element.name == "face";
  const bool is_strip = element.name == "tristrips";
  int ix = -1, iy = -1, iz = -1;
  for (size_t p = 0; p < element.properties.size(); ++p) {
    const std::string& n = element.properties[p].name;
    if (n == "x") ix = int(p);
    if (n == "y") iy = int(p);
    if (n == "z") iz = int(p);
  }
  if (is_vertex && (ix < 0 || iy < 0 || iz < 0))
    throw FileError(path, "element 'vertex' lacks an x, y or z property");
  std::vector<uint32_t> list;
  for (size_t row = 0; row < element.count; ++row) {
    glm::vec3 position(0.0f);
    for (size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      const PlyRow what{element.name, row};
      if (!property.is_list) {
        double v = body->Read(property.value_type, what);
        if (int(p) == ix) position.x = float(v);
        if (int(p) == iy) position.y = float(v);
        if (int(p) == iz) position.z = float(v);
        continue;
      }
      double count = body->Read(property.count_type, what);
      // A list cannot hold more entries than the file has bytes.
      if (!std::isfinite(count) || count < 0 || count != std::floor(count) ||
          count > double(body->Size())) {
        throw FileError(path, what.Name() + ": invalid list length " + std::to_string(count));
      }
      const bool indices =
          (is_face && (property.name == "vertex_indices" || property.name == "vertex_index")) ||
          (is_strip && property.name == "vertex_indices");
      list.clear();
      for (size_t k = 0; k < size_t(count); ++k) {
        double v = body->Read(property.value_type, what);
        if (!indices) continue;
        if (is_strip && v == -1.0) {
          list.push_back(kNoFace);  // strip restart marker
          continue;
        }
        if (v < 0 || v >= double(declared_vertices) || v != std::floor(v))
          throw IndexOutOfRange(path, what, v, declared_vertices);
        list.push_back(uint32_t(v));
      }
      if (!indices) continue;
      if (is_face)
        builder->AddPolygon(list.data(), list.size());
      else
        AddStrips(list, builder);
    }
    if (is_vertex) builder->AddVertex(position);
  }
}

}  // namespace

Mesh ReadPly(const std::string& path) {
  const MappedFile file(path);
  const std::string_view data = file.bytes();
  const PlyHeader header = ParsePlyHeader(path, data);
  // Binary bodies can be checked against the file size up front when all rows have fixed size,
  // which catches a lying vertex count before anything is parsed.
  MeshBuilder builder(path);
  PlyBody body(path, data, header.body_start, header.format);
  body.SetLine(header.lines + 2);
  size_t declared_vertices = 0;
  // An honest but huge file: refused by its header's counts, not by running out of memory
  // (a 100 M-vertex PLY under a 2.5 GB limit ended in bad_alloc).
  for (const PlyElement& element : header.elements) {
    if (element.properties.empty()) continue;
    if (element.name == "face") CheckTriangleCount(path, double(element.count));
    if (element.name == "vertex" && double(element.count) > CurrentLimits().max_mesh_mtri * 1e6)
      throw FileError(path, "the header declares " + FormatFixed(element.count / 1e6, 1) +
                                " million vertices, more than the mesh limit of " +
                                FormatFixed(CurrentLimits().max_mesh_mtri, 1) +
                                " million (raise it with --max-mesh-mtri)");
  }
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex") declared_vertices = element.count;
    // Rows without properties hold no data: nothing to read, however many are declared.
    if (element.properties.empty()) continue;
    if (element.name == "vertex" && ReadPlyVerticesFast(element, &body, &builder)) continue;
    if (element.name == "face" &&
        ReadPlyFacesFast(path, element, declared_vertices, &body, &builder))
      continue;
    ReadPlyElement(path, element, declared_vertices, &body, &builder);
  }
  if (const size_t at = body.TrailingDataAt(); at != std::string::npos)
    throw FileError(path, "data after the last declared element, at byte " + std::to_string(at) +
                              " (the header's counts are too small)");
  return builder.Finish();
}

}  // namespace campelo
