// campelo's public face: the four in-memory entry points of the toolkit and the types they take
// and return. Everything here works on data in memory; the path-based jobs of the `campelo`
// executable (app/jobs/) are thin wrappers that load files, call these, and write files.
//
//   Render        a mesh in a style from a view → every pass (final, lines, shading, shadow,
//                 G-buffer, visible object-space lines)                    paper §3
//   FitStyle      a drawing scan (+ optional line mask, light guides, tone regions) → a style
//                 and how each part of it was measured                    paper §3.3.1, §3.4.1
//   Evaluate      a render crop against a drawing crop → line and illumination scores, 0–10
//                                                                         paper §3.2, §3.6
//   AnalyzeSurvey votes and questions → Tables 4–6, intervals, reliability, audit   paper §4
//
// Errors in the caller's data are campelo::InputError (core/error.h), with a message naming
// what is wrong; warnings go through campelo::Warn. Units: pixels with the origin top-left and
// y down for images; brightness is Rec.601 luma of encoded values in [0, 1].
#pragma once

#include "calibrate/scan_image.h"       // Scan, LoadScan
#include "calibrate/style_fit.h"        // FitStyle, StyleFitInputs, StyleFitResult
#include "core/error.h"                 // InputError, Warn
#include "core/image.h"                 // Image, ReadImage, WriteImage
#include "core/version.h"               // kCampeloVersion
#include "evaluate/evaluate_job.h"      // Evaluate, PairResult
#include "render/frame/renderer.h"      // Render, Renderer, RenderPasses
#include "render/scene/mesh_io.h"       // Mesh, LoadMesh
#include "render/scene/procedural.h"    // MakeDefaultScene, MakeSphere, MakeBox
#include "render/style/style.h"         // Style, PresetStyle, LoadStyle, StyleToJson
#include "render/style/style_schema.h"  // StyleKeys
#include "render/view/view.h"           // View
#include "survey/survey_report.h"       // AnalyzeSurvey, SurveyInputs, SurveyReport
