// The Python face of include/campelo/campelo.h (pybind11): a thin layer over the public tier
// alone (tests/check_layers.py holds it so), each function one call of the C++ API. Passes come
// back as NumPy arrays that share the C++ buffers (each array keeps the pass it views alive, no
// pixel is copied); images handed in are read in place when they are C-contiguous float32. The GIL
// is released while C++ renders, profiles or analyses. campelo::InputError becomes
// campelo.InputError (a ValueError) with the same message.
#include <campelo/campelo.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace py = pybind11;

namespace campelo {
namespace {

// nlohmann::json → Python objects, through the json module (a style or a report is small).
py::object ToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}
// allow_nan=False: Python's json writes NaN, Infinity and 1e400 (as inf) as tokens JSON does
// not have, which nlohmann then refused in its own words; a style dict must say which key.
nlohmann::json FromPython(const py::handle& o) {
  std::string text;
  try {
    text = py::module_::import("json")
               .attr("dumps")(o, py::arg("allow_nan") = false)
               .cast<std::string>();
  } catch (const py::error_already_set& e) {
    throw InputError("a style dict must hold finite numbers, strings, lists and dicts only (" +
                     std::string(e.what()).substr(0, 200) + ")");
  }
  return nlohmann::json::parse(text);
}

// An angle given from Python: a number (None is handled by the caller), else InputError.
float AngleArgument(const py::object& value, const char* name) {
  if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value))
    throw InputError(std::string(name) + ": a number of degrees, not " +
                     py::repr(value).cast<std::string>());
  const double d = value.cast<double>();
  if (!std::isfinite(d)) throw InputError(std::string(name) + ": a finite number of degrees");
  return float(d);
}

// An array that views `owner`'s floats; the capsule keeps the owner alive.
template <typename Owner, typename T>
py::array_t<T> ViewOf(std::shared_ptr<Owner> owner, const T* data, std::vector<py::ssize_t> shape) {
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t stride = sizeof(T);
  for (size_t k = shape.size(); k-- > 0;) strides[k] = stride, stride *= shape[k];
  auto* keep = new std::shared_ptr<Owner>(std::move(owner));
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<Owner>*>(p); });
  return py::array_t<T>(shape, strides, data, base);
}

// The mesh's buffers are checked once, when it is read (indices in range, finite positions):
// a view written through would hand the renderer an index past the end, so they are read-only.
template <typename T>
py::array_t<T> ReadOnly(py::array_t<T> array) {
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

// A NumPy image (H×W×3 RGB, H×W×4 RGBA or H×W grey) as an Image: uint8 over 255, uint16 over
// 65535 (a 16-bit scan), floats as they are, which must then lie in [0, 1] and be finite (a
// float array in 0..255 was clamped to white, an all-NaN one gave NaN statistics). Copies: the
// array's buffer belongs to Python.
Image ImageFromArray(const py::array& array, const std::string& what) {
  if (array.ndim() != 2 && !(array.ndim() == 3 && (array.shape(2) == 3 || array.shape(2) == 4)))
    throw InputError(what + ": an image is an H×W or H×W×3 array, not shape " +
                     py::str(py::tuple(py::cast(std::vector<py::ssize_t>(
                                 array.shape(), array.shape() + array.ndim()))))
                         .cast<std::string>());
  const char kind = array.dtype().kind();
  float scale = 1.0f;
  if (array.dtype().is(py::dtype::of<uint8_t>()))
    scale = 1.0f / 255.0f;
  else if (array.dtype().is(py::dtype::of<uint16_t>()))
    scale = 1.0f / 65535.0f;
  else if (kind != 'f')
    throw InputError(what + ": an image array is uint8, uint16 or float in [0, 1], not " +
                     py::str(array.dtype()).cast<std::string>());
  auto floats = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!floats) throw InputError(what + ": the array is not numeric");
  Image image(int(floats.shape(1)), int(floats.shape(0)),
              floats.ndim() == 3 ? int(floats.shape(2)) : 1);
  std::transform(floats.data(), floats.data() + floats.size(), image.pixels.begin(),
                 [scale](float v) { return v * scale; });
  if (kind == 'f') {
    float lo = 0, hi = 0;
    bool finite = true;
    for (float v : image.pixels) {
      finite = finite && std::isfinite(v);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (!finite) throw InputError(what + ": the array holds NaN or infinite values");
    if (lo < -1e-3f || hi > 1.0f + 1e-3f) {
      char span[64];
      std::snprintf(span, sizeof span, "%g to %g", double(lo), double(hi));
      throw InputError(what + ": a float image lies in [0, 1]; this one spans " + span +
                       (hi > 1.5f ? " (divide by 255, or pass the uint8 array)" : ""));
    }
  }
  return image;
}

Region RegionFrom(const py::object& rect, const py::object& polygon, const py::object& paper,
                  const py::object& mask) {
  Region region;
  if (!rect.is_none()) {
    const auto r = rect.cast<std::vector<double>>();
    if (r.size() != 4) throw InputError("rect: (x, y, w, h)");
    region.rect = std::array<double, 4>{r[0], r[1], r[2], r[3]};
  }
  if (!polygon.is_none())
    for (const auto& p : polygon.cast<std::vector<std::vector<double>>>()) {
      if (p.size() != 2) throw InputError("polygon: a list of (x, y) points");
      region.polygon.push_back({p[0], p[1]});
    }
  if (py::isinstance<py::str>(paper)) {
    if (paper.cast<std::string>() != "outside")
      throw InputError("paper: (x, y, w, h), a luma, or \"outside\" (the sheet outside the mask)");
    region.paper_outside_mask = true;
  } else if (py::isinstance<py::float_>(paper) || py::isinstance<py::int_>(paper)) {
    region.paper_tone = paper.cast<double>();
  } else if (!paper.is_none()) {
    const auto r = paper.cast<std::vector<double>>();
    if (r.size() != 4) throw InputError("paper: (x, y, w, h)");
    region.paper_rect = std::array<double, 4>{r[0], r[1], r[2], r[3]};
  }
  if (!mask.is_none()) {
    const py::array m = py::array::ensure(mask);
    if (!m || m.ndim() != 2) throw InputError("mask: an H×W array");
    region.mask = ImageFromArray(m, "mask");
  }
  return region;
}

View MakeView(int width, int height, py::object azimuth, py::object elevation,
              const std::string& model_up) {
  View view;
  view.width = width, view.height = height;
  if (!azimuth.is_none()) view.azimuth_deg = AngleArgument(azimuth, "azimuth");
  if (!elevation.is_none()) view.elevation_deg = AngleArgument(elevation, "elevation");
  if (!ParseAxis(model_up, &view.model_up))
    throw InputError("model_up: an axis (+x, -y, +z, ...), not '" + model_up + "'");
  std::string why;
  if (!view.IsValid(&why)) throw InputError(why);
  return view;
}

Style StyleFrom(const py::object& style) {
  if (style.is_none()) return PresetStyle("campelo");
  if (py::isinstance<Style>(style)) return style.cast<Style>();
  if (py::isinstance<py::str>(style)) return PresetStyle(style.cast<std::string>());
  return StyleFromJson(FromPython(style), "style", "campelo");
}

// The passes of `frame` as arrays viewing its images, which the arrays keep alive.
py::dict PassesDict(std::shared_ptr<const Frame> frame) {
  auto image = [&](const Image& im) -> py::object {
    if (im.pixels.empty()) return py::none();
    std::vector<py::ssize_t> shape = {im.height, im.width};
    if (im.channels > 1) shape.push_back(im.channels);
    return ViewOf(frame, im.pixels.data(), shape);
  };
  const Frame& f = *frame;
  py::dict out;
  out["final"] = image(f.final_image);
  out["procedural"] = image(f.procedural);
  out["lines"] = image(f.lines);
  out["shading"] = image(f.shading);
  out["shadow"] = image(f.shadow);
  out["wash"] = image(f.wash);
  out["heightening"] = image(f.heightening);
  out["paper"] = image(f.paper);
  out["lines_geometry"] = image(f.lines_geometry);
  out["lines_normal_depth"] = image(f.lines_normal_depth);
  out["mask"] = image(f.mask);
  out["depth"] = image(f.depth);
  out["normal"] = image(f.normal);
  py::dict ms;
  ms["total"] = f.total_ms;
  out["timings_ms"] = ms;
  return out;
}

RenderOptions OptionsFor(const std::string& view_choice,
                         std::shared_ptr<const DrawingExemplar> exemplar = nullptr) {
  RenderOptions options;
  options.view_choice = view_choice;
  options.exemplar = std::move(exemplar);
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  return options;
}
}  // namespace
}  // namespace campelo

PYBIND11_MODULE(_campelo, m) {
  using namespace campelo;
  m.doc() = "campelo: 3D scans drawn as Renaissance pen, wash and white heightening (C++ core)";
  m.attr("__version__") = kCampeloVersion;
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const EnvironmentError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  py::class_<Mesh, std::shared_ptr<Mesh>>(m, "Mesh", "A triangle mesh (world units).")
      .def_property_readonly("vertex_count", [](const Mesh& mesh) { return mesh.positions.size(); })
      .def_property_readonly("triangle_count",
                             [](const Mesh& mesh) { return mesh.triangles.size(); })
      .def_property_readonly(
          "positions",
          [](std::shared_ptr<Mesh> mesh) {
            return ReadOnly(
                ViewOf(mesh, &mesh->positions[0].x, {py::ssize_t(mesh->positions.size()), 3}));
          },
          "V×3 float32, a read-only view of the mesh's own buffer (the renderer trusts it)")
      .def_property_readonly(
          "triangles",
          [](std::shared_ptr<Mesh> mesh) {
            return ReadOnly(
                ViewOf(mesh, &mesh->triangles[0].x, {py::ssize_t(mesh->triangles.size()), 3}));
          },
          "T×3 uint32 vertex indices, a read-only view")
      .def_property_readonly("bounds",
                             [](const Mesh& mesh) {
                               const Bounds3 b = mesh.Bounds();
                               return py::make_tuple(py::make_tuple(b.lo.x, b.lo.y, b.lo.z),
                                                     py::make_tuple(b.hi.x, b.hi.y, b.hi.z));
                             })
      .def("__repr__", [](const Mesh& mesh) {
        return "<campelo.Mesh " + std::to_string(mesh.positions.size()) + " vertices, " +
               std::to_string(mesh.triangles.size()) + " triangles>";
      });

  m.def(
      "load_mesh",
      [](const std::string& path, float weld) {
        MeshLoadOptions options;
        options.weld_tolerance = weld;
        py::gil_scoped_release release;
        return std::make_shared<Mesh>(LoadMesh(path, options));
      },
      py::arg("path"), py::arg("weld") = 1e-6f,
      "A .ply, .obj, .stl, .gltf or .glb mesh; vertices closer than weld × its size are merged "
      "(negative: none).");
  m.def(
      "default_scene", [] { return std::make_shared<Mesh>(MakeDefaultScene()); },
      "The built-in scene (a bust on a plinth).");

  py::class_<Style>(m, "Style", "A drawing style: every key of `campelo style defaults`.")
      .def_static("defaults", &PresetStyle, py::arg("preset") = "campelo",
                  "A preset: campelo, paper, phong, toon or lines.")
      .def_static(
          "from_dict",
          [](const py::object& d, const std::string& preset) {
            return StyleFromJson(FromPython(d), "style", preset);
          },
          py::arg("style"), py::arg("preset") = "campelo",
          "Keys over a preset (a 'preset' key picks another); unknown keys and out-of-range "
          "values raise InputError naming the dotted key.")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& preset) {
            return StyleFromJsonText(text, "style", preset);
          },
          py::arg("text"), py::arg("preset") = "campelo")
      .def_static("load", &LoadStyle, py::arg("path"), py::arg("preset") = "campelo")
      .def("to_dict", [](const Style& s) { return ToPython(StyleToJson(s)); })
      .def("to_json", [](const Style& s) { return StyleToJson(s).dump(2); })
      .def("__repr__", [](const Style& s) { return "<campelo.Style '" + s.name + "'>"; });

  py::class_<DrawingExemplar, std::shared_ptr<DrawingExemplar>>(
      m, "Exemplar", "A crop of a drawing's scan for drawing by example (campelo.load_exemplar).")
      .def_property_readonly(
          "size",
          [](const DrawingExemplar& e) { return py::make_tuple(e.rgb.width, e.rgb.height); })
      .def_readonly("source", &DrawingExemplar::source)
      .def_readonly("notes", &DrawingExemplar::notes)
      .def("__repr__", [](const DrawingExemplar& e) {
        return "<campelo.Exemplar " + e.source + " " + std::to_string(e.rgb.width) + "x" +
               std::to_string(e.rgb.height) + ">";
      });
  m.def(
      "load_exemplar",
      [](const std::string& path, std::optional<std::array<int, 4>> rect,
         std::optional<std::vector<std::array<float, 2>>> polygon,
         std::optional<std::array<int, 4>> paper) {
        std::vector<glm::vec2> points;
        if (polygon)
          for (const auto& p : *polygon) points.emplace_back(p[0], p[1]);
        py::gil_scoped_release release;
        return std::make_shared<DrawingExemplar>(LoadDrawingExemplar(path, rect, points, paper));
      },
      py::arg("path"), py::arg("rect") = py::none(), py::arg("polygon") = py::none(),
      py::arg("paper") = py::none(),
      "A drawing's crop for render(..., exemplar=): rect and paper (x, y, w, h) and the figure "
      "polygon [(x, y), ...] in scan pixels, as `campelo render --exemplar` takes them.");

  py::class_<RenderSession, std::shared_ptr<RenderSession>>(
      m, "Renderer",
      "A mesh made ready to render (its BVH built once): for many views or styles of one mesh.")
      .def(py::init([](std::shared_ptr<Mesh> mesh) {
             py::gil_scoped_release release;
             return std::make_shared<RenderSession>(std::move(mesh));
           }),
           py::arg("mesh"))
      .def(
          "render",
          [](RenderSession& session, const py::object& style, int width, int height,
             py::object azimuth, py::object elevation, const std::string& model_up,
             const std::string& view_choice, std::shared_ptr<const DrawingExemplar> exemplar) {
            const View view = MakeView(width, height, azimuth, elevation, model_up);
            const Style s = StyleFrom(style);
            const RenderOptions options = OptionsFor(view_choice, std::move(exemplar));
            std::shared_ptr<const Frame> frame;
            {
              py::gil_scoped_release release;
              frame = std::make_shared<const Frame>(session.Render(view, s, options));
            }
            return PassesDict(frame);
          },
          py::arg("style") = py::none(), py::arg("width") = 512, py::arg("height") = 512,
          py::arg("azimuth") = py::none(), py::arg("elevation") = py::none(),
          py::arg("model_up") = "+y", py::arg("view") = "auto", py::arg("exemplar") = nullptr,
          "As campelo.render, on this renderer's mesh; each render's arrays are its own.");

  m.def(
      "render",
      [](std::shared_ptr<Mesh> mesh, const py::object& style, int width, int height,
         py::object azimuth, py::object elevation, const std::string& model_up,
         const std::string& view_choice, std::shared_ptr<const DrawingExemplar> exemplar) {
        View view = MakeView(width, height, azimuth, elevation, model_up);
        const Style s = StyleFrom(style);
        // The built-in scene, looked at from its own elevation, as the command line does.
        if (!mesh) view.default_elevation_deg = kDefaultSceneElevationDeg;
        const RenderOptions options = OptionsFor(mesh ? view_choice : "front", std::move(exemplar));
        std::shared_ptr<const Frame> frame;
        {
          py::gil_scoped_release release;
          frame = std::make_shared<const Frame>(
              Render(mesh ? *mesh : MakeDefaultScene(), s, view, options));
        }
        return PassesDict(frame);
      },
      py::arg("mesh") = nullptr, py::arg("style") = py::none(), py::arg("width") = 512,
      py::arg("height") = 512, py::arg("azimuth") = py::none(), py::arg("elevation") = py::none(),
      py::arg("model_up") = "+y", py::arg("view") = "auto", py::arg("exemplar") = nullptr,
      "Renders every pass, as `campelo render`: a dict of NumPy arrays (final H×W×3, lines, "
      "shading, shadow, wash, heightening, paper (the sheet's texture factor, H×W×3 when foxing "
      "tints it), lines_geometry, lines_normal_depth, mask, "
      "depth, normal H×W×3), each a view of the render's own buffers (no copy). mesh None: the "
      "built-in scene. style: a Style, a preset name or a dict of keys over the campelo preset. "
      "Angles in degrees; view 'auto' turns a mesh to its most telling azimuth unless its front "
      "is as good, 'front' keeps azimuth 0. exemplar: a campelo.load_exemplar crop; the final "
      "image is then drawn in its marks and 'procedural' holds the render before.");

  m.def(
      "read_image",
      [](const std::string& path) {
        auto image = std::make_shared<Image>();
        {
          py::gil_scoped_release release;
          *image = ReadImage(path);
        }
        std::vector<py::ssize_t> shape = {image->height, image->width};
        if (image->channels > 1) shape.push_back(image->channels);
        return ViewOf(image, image->pixels.data(), shape);
      },
      py::arg("path"), "An image file as an H×W×C float32 array in [0, 1] (OpenImageIO).");
  m.def(
      "write_image",
      [](const std::string& path, const py::array& array) {
        auto floats = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
        if (!floats || floats.ndim() < 2 || floats.ndim() > 3)
          throw InputError(path + ": an image is an H×W or H×W×C numeric array");
        Image image(int(floats.shape(1)), int(floats.shape(0)),
                    floats.ndim() == 3 ? int(floats.shape(2)) : 1);
        std::copy(floats.data(), floats.data() + floats.size(), image.pixels.begin());
        py::gil_scoped_release release;
        WriteImage(image, path);
      },
      py::arg("path"), py::arg("image"),
      "Writes an H×W or H×W×C float array in [0, 1] (format by extension), atomically.");

  m.def(
      "profile",
      [](const py::array& image, py::object rect, py::object polygon, py::object paper,
         py::object mask, int height) {
        const Image rgb = ImageFromArray(image, "image");
        const Region region = RegionFrom(rect, polygon, paper, mask);
        nlohmann::json p;
        {
          py::gil_scoped_release release;
          p = Profile(rgb, region, height);
        }
        return ToPython(p);
      },
      py::arg("image"), py::arg("rect") = py::none(), py::arg("polygon") = py::none(),
      py::arg("paper") = py::none(), py::arg("mask") = py::none(), py::arg("height") = 256,
      "The style profile of an image region (as `campelo evaluate profile`): rect (x, y, w, h) "
      "pixels, polygon [(x, y)…], paper (x, y, w, h) | luma | 'outside' (with mask H×W). A "
      "statistic the region has nothing for is None.");

  m.def(
      "evaluate",
      [](const py::array& render, const py::array& drawing, py::object render_rect,
         py::object render_mask, py::object drawing_rect, py::object drawing_polygon,
         py::object drawing_paper, const std::string& characteristic) {
        const Image r = ImageFromArray(render, "render"), d = ImageFromArray(drawing, "drawing");
        const Region rr = RegionFrom(
            render_rect, py::none(),
            render_mask.is_none() ? py::object(py::none()) : py::object(py::str("outside")),
            render_mask);
        const Region dr = RegionFrom(drawing_rect, drawing_polygon, drawing_paper, py::none());
        EvaluateResult result;
        {
          py::gil_scoped_release release;
          result = Evaluate(r, rr, d, dr, characteristic, "pair");
        }
        return ToPython(result.report);
      },
      py::arg("render"), py::arg("drawing"), py::arg("render_rect") = py::none(),
      py::arg("render_mask") = py::none(), py::arg("drawing_rect") = py::none(),
      py::arg("drawing_polygon") = py::none(), py::arg("drawing_paper") = py::none(),
      py::arg("characteristic") = "both",
      "Scores a render region against a drawing region (0–10), as `campelo evaluate`.");

  m.def(
      "survey_report",
      [](const std::string& votes, const std::string& questions, int bootstrap, uint64_t seed,
         std::optional<std::pair<int, int>> scale, std::optional<std::pair<int, int>> control,
         std::optional<std::pair<double, double>> thresholds) {
        nlohmann::json report;
        {
          py::gil_scoped_release release;
          std::optional<VoteScale> declared;
          if (scale) declared = VoteScale{scale->first, scale->second};
          SurveyRequest request = ReadSurvey(votes, questions, declared);
          request.bootstrap_resamples = bootstrap, request.seed = seed;
          request.control_pair = control;
          if (thresholds) request.low = thresholds->first, request.high = thresholds->second;
          report = AnalyzeSurvey(request);
        }
        return ToPython(report);
      },
      py::arg("votes"), py::arg("questions") = "", py::arg("bootstrap") = 10000,
      py::arg("seed") = 2011, py::arg("scale") = py::none(),
      py::arg("control") = std::pair<int, int>{5, 11}, py::arg("thresholds") = py::none(),
      "Tables 4–6 of the paper from a votes file, as `campelo survey`.");
}
