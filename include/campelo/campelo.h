// campelo's public tier: the in-memory entry points of the toolkit and the types they take and
// return; nothing here includes an internal header (tests/check_layers.py holds it so). The
// path-based jobs of the `campelo` executable (app/jobs/) load files, call the libraries, and
// write files.
//
//   Render        a mesh in a style from a view → every pass of the frame   paper §3
//   FitStyle      a drawing scan (+ optional line mask, light guides, tone regions) → a style
//                 and how each part of it was measured                     paper §3.3.1, §3.4.1
//   Evaluate      a render region against a drawing region → scores 0–10   paper §3.2, §3.6
//   Profile       the style statistics of one region
//   AnalyzeSurvey votes and questions → Tables 4–6, intervals, reliability  paper §4
//
// Errors in the caller's data are campelo::InputError, with a message naming what is wrong;
// warnings go through campelo::Warn. Units: pixels with the origin top-left and y down for
// images; brightness is Rec.601 luma of encoded values in [0, 1].
#pragma once

#include <campelo/error.h>     // InputError, EnvironmentError, Warn, SetWarningSink
#include <campelo/evaluate.h>  // Evaluate, Profile, Region, EvaluateResult
#include <campelo/fit.h>       // FitStyle, FitRequest, FitResult, GuideSet, ToneRegion
#include <campelo/image.h>     // Image, ReadImage, WriteImage
#include <campelo/mesh.h>      // Mesh, LoadMesh, MakeDefaultScene
#include <campelo/render.h>    // Render, RenderSession, Frame, RenderOptions
#include <campelo/style.h>     // Style, PresetStyle, LoadStyle, StyleFromJson, StyleToJson
#include <campelo/survey.h>    // AnalyzeSurvey, ReadSurvey, SurveyRequest, VoteTable
#include <campelo/version.h>   // kCampeloVersion
#include <campelo/view.h>      // View, ParseAxis
