#include "commands.h"
#include "messages.h"
#include "swing.h"

#include "tuft/atomic_file.h"
#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/hairstyle.h"
#include "tuft/inside.h"
#include "tuft/project.h"
#include "tuft/vtk/budget.h"
#include "tuft/vtk/head_io.h"
#include "tuft/vtk/render.h"
#include "tuft/vtk/scene.h"
#include "tuft/vtk/scene_export.h"
#include "tuft/vtk/scene_rig.h"
#include "tuft/vtk/writers.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace tuft::cli {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string formatNumber(double value, int precision) {
  std::ostringstream out;
  out << std::setprecision(precision) << value;
  return out.str();
}

std::string headDescription(const HeadReference& head) {
  return printable(head.builtin.empty() ? "file " + head.path : "builtin " + head.builtin);
}

} // namespace

void parseSize(const std::string& text, const std::string& what, int& width, int& height) {
  const std::size_t x = text.find_first_of("xX");
  auto isNumber = [](const std::string& s) {
    return !s.empty() && s.size() <= 6 &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  if (x == std::string::npos || !isNumber(text.substr(0, x)) || !isNumber(text.substr(x + 1))) {
    throw InvalidInput(what + " \"" + text + "\": expected WIDTHxHEIGHT in pixels, e.g. 800x600");
  }
  width = std::stoi(text.substr(0, x));
  height = std::stoi(text.substr(x + 1));
  if (width < 1 || height < 1 || width > 8192 || height > 8192) {
    throw InvalidInput(what + " \"" + text + "\": each side must be 1..8192 pixels");
  }
}

namespace {

// The sweep options of an export: the project's, or what fits the budget and the overrides.
// Says what it chose whenever the user asked for anything but the project's settings.
SweepOptions exportSweep(const vtk::Scene& scene, const ExportOptions& options) {
  SweepOptions base = scene.project.settings.sweep;
  base.threads = options.threads;
  if (options.maxTriangles == 0 && options.sides == 0 && options.samples == 0) return base;
  vtk::TriangleBudget budget;
  budget.maxTriangles = options.maxTriangles;
  if (options.sides != 0) budget.sides = options.sides;
  if (options.samples != 0) budget.samplesPerSegment = options.samples;
  const ProjectSettings& settings = scene.project.settings;
  const vtk::BudgetChoice choice = vtk::fitTriangleBudget(
      hairGeometry(scene.hairstyle.tufts, settings), scene.head.center, settings.f, base, budget);
  std::cout << "sweep: " << vtk::describeSweep(choice.sweep) << ": " << choice.triangles
            << " triangles";
  if (options.maxTriangles != 0) {
    std::cout << " ("
              << formatNumber(100.0 * double(choice.triangles) / double(options.maxTriangles), 3)
              << "% of --max-triangles " << options.maxTriangles << ")";
  }
  std::cout << "\n";
  return choice.sweep;
}

} // namespace

ExitStatus runExport(const ExportOptions& options) {
  // Check what costs nothing before sweeping the whole hairstyle.
  const std::vector<std::string> formats = vtk::hairFormats();
  if (std::find(formats.begin(), formats.end(), lowerExtension(options.output)) == formats.end()) {
    std::string list;
    for (const std::string& f : formats) list += (list.empty() ? "" : ", ") + f;
    throw InvalidInput(options.output + ": unknown file type \"" + lowerExtension(options.output) +
                       "\"; supported: " + list);
  }
  // A rig needs a scene format (docs/rig.md, "Export"); spring bones are a glTF extension.
  const std::string ext = lowerExtension(options.output);
  const bool sceneFormat = vtk::sceneFormatFor(options.output).has_value();
  if (options.springBones && ext != ".gltf" && ext != ".glb") {
    throw InvalidInput("--spring-bones: a " + ext +
                       " file cannot carry spring bones (VRMC_springBone is a glTF extension); "
                       "write .gltf or .glb");
  }
  if (options.rig && !sceneFormat) {
    throw InvalidInput("--rig: a " + ext +
                       " file cannot carry joints and skins; write .gltf, .glb or .fbx");
  }
  // Before any work, what could not be written anyway; no output replaces an input.
  CommandInputs inputs;
  inputs.add(options.project, "the project");
  checkOutputPath(options.output);
  vtk::Scene scene = vtk::loadSceneUnswept(options.project);
  vtk::declareHeadFiles(inputs, scene.project.head,
                        std::filesystem::path(options.project).parent_path().string());
  checkOutputPath(options.output);
  vtk::sweepScene(scene, exportSweep(scene, options));
  if (options.maxTriangles != 0 && scene.mesh.triangleCount() > options.maxTriangles) {
    // The budget's counts come from the sweep's own sampling; this would be a defect.
    throw Error("the sweep made " + std::to_string(scene.mesh.triangleCount()) +
                " triangles, over --max-triangles " + std::to_string(options.maxTriangles));
  }

  vtk::HairFileOptions file;
  file.projectName = scene.project.name;
  if (options.withHead) file.head = &scene.head;
  // A project that has a rig is exported with it into the formats that carry one.
  const bool rig =
      options.rig || options.springBones || (sceneFormat && scene.project.settings.rig.has_value());
  vtk::SceneRig sceneRig;
  if (rig) {
    sceneRig = vtk::buildSceneRig(scene, options.springBones);
    file.rig = &sceneRig;
  }
  std::map<std::int32_t, std::string> names;
  for (const Tuft& tuft : scene.hairstyle.tufts) names[tuft.id] = tuft.name;
  for (const TuftRange& range : scene.mesh.tufts) file.tuftNames.push_back(names[range.tuftId]);
  const std::vector<std::string> written = vtk::writeHair(scene.mesh, options.output, file);

  std::cout << "wrote " << printable(options.output);
  // A .gltf's buffer goes beside it under a name of its own: say which, so that it is copied too.
  for (std::size_t i = 1; i < written.size(); ++i) std::cout << " and " << printable(written[i]);
  std::cout << ": " << scene.hairstyle.tufts.size() << " tufts, " << scene.mesh.vertexCount()
            << " points, " << scene.mesh.triangleCount() << " triangles";
  if (options.withHead) {
    std::cout << ", and the head: " << scene.head.vertices.size() << " points, "
              << scene.head.triangles.size() << " triangles";
  }
  if (rig) {
    std::size_t joints = 1; // the head joint
    for (const TuftRig& chain : sceneRig.chains) joints += chain.joints.size();
    std::cout << "; rig: " << joints << " joints in " << sceneRig.chains.size() << " chains"
              << (options.springBones ? ", with spring bones" : "");
  }
  std::cout << "\n";
  return 0;
}

ExitStatus runRender(const RenderCommandOptions& options) {
  vtk::RenderOptions render;
  parseSize(options.size, "--size", render.width, render.height);
  render.view = options.view;
  render.style = options.style;
  render.showHead = !options.noHead;
  // Before any work, what could not be written anyway; no output replaces an input.
  CommandInputs inputs;
  inputs.add(options.project, "the project");
  inputs.add(options.baseline, "the baseline");
  checkOutputPath(options.output);
  // A baseline that is there is read before any work too: a corrupt or truncated one is
  // refused at once (png_read.cpp) rather than after the rendering.
  vtkSmartPointer<vtkImageData> baseline;
  std::error_code baselineError;
  if (!options.baseline.empty() && std::filesystem::exists(options.baseline, baselineError))
    baseline = vtk::readPng(options.baseline);

  const vtk::Scene scene = vtk::loadScene(options.project, options.threads);
  vtk::declareHeadFiles(inputs, scene.project.head,
                        std::filesystem::path(options.project).parent_path().string());
  checkOutputPath(options.output);
  std::string why;
  if (!vtk::displayAvailable(&why)) {
    // The library says what is wrong; what to do about it is the command line's to say.
    throw IoError("cannot render " + options.project + ": " + why +
                  "; VTK 9.1 from Debian renders through X11/GLX only; run under a virtual X "
                  "server (xvfb-run -a tuft render ...), or export the hair (tuft export "
                  "PROJECT -o hair.vtp --with-head) and render the .vtp with "
                  "app/cli/osmesa_render.py and VTK's Python wheel through OSMesa "
                  "(docs/interop.md)");
  }
  vtkSmartPointer<vtkImageData> image;
  if (options.swingTime >= 0.0) {
    // A moment of the swing (swing.h), framed as the rest pose is, so that pictures of
    // several moments line up.
    HairMesh posedHair;
    HeadMesh posedHead;
    std::array<double, 6> restBounds{};
    poseSwing(scene, options.swingTime, posedHair, posedHead, restBounds);
    render.frameBounds = restBounds;
    image = vtk::renderHairstyle(posedHead, posedHair, render);
  } else {
    image = vtk::renderHairstyle(scene.head, scene.mesh, render);
  }
  vtk::writePng(image, options.output);
  std::cout << "wrote " << printable(options.output) << " (" << render.width << "x" << render.height
            << ", " << render.view << ")\n";
  if (options.baseline.empty()) return 0;

  if (!baseline) {
    std::cerr << "tuft: no baseline " << printable(options.baseline)
              << "; the rendered picture is at " << printable(options.output) << "\n";
    return 3;
  }
  const vtk::ImageComparison comparison = vtk::compareImages(image, baseline, options.threshold);
  const std::string sizes = "picture " + std::to_string(comparison.width) + "x" +
                            std::to_string(comparison.height) + ", baseline " +
                            std::to_string(comparison.baselineWidth) + "x" +
                            std::to_string(comparison.baselineHeight);
  const bool sameSize = comparison.width == comparison.baselineWidth &&
                        comparison.height == comparison.baselineHeight;
  std::cout << "compared with " << printable(options.baseline) << ": error "
            << (sameSize ? formatNumber(comparison.error, 6) : std::string("n/a")) << ", threshold "
            << formatNumber(comparison.threshold, 6) << ", " << sizes << ": "
            << (comparison.passed ? "passed" : "FAILED") << "\n";
  if (comparison.passed) return 0;
  if (!sameSize) {
    std::cerr << "tuft: " << printable(options.output) << " and baseline "
              << printable(options.baseline) << " differ in size (" << sizes << ")\n";
  } else {
    std::cerr << "tuft: " << printable(options.output) << " differs from baseline "
              << printable(options.baseline) << ": error " << formatNumber(comparison.error, 6)
              << " > threshold " << formatNumber(comparison.threshold, 6) << " (" << sizes << ")\n";
  }
  return 3;
}

ExitStatus runInfo(const InfoOptions& options) {
  const vtk::Scene scene = vtk::loadScene(options.project, options.threads);
  const Project& project = scene.project;
  const Bounds bounds = scene.mesh.bounds();
  // Each tuft's buried root (P_0 to S_1, paper 3.1) is in the head on purpose: left out.
  InsideOptions insideOptions;
  insideOptions.rootFraction = 0.0;
  insideOptions.tuftRootFractions = rootArcFractions(
      hairGeometry(scene.hairstyle.tufts, project.settings), scene.head.center, project.settings.f);
  insideOptions.threads = options.threads;
  const InsideReport inside = measureInside(scene.mesh, *scene.surface, insideOptions);

  if (options.json) {
    nlohmann::ordered_json out;
    out["file"] = options.project;
    out["name"] = project.name;
    out["head"] = {{"builtin", project.head.builtin},
                   {"path", project.head.path},
                   {"name", scene.head.name},
                   {"center", {scene.head.center.x, scene.head.center.y, scene.head.center.z}},
                   {"points", scene.head.vertices.size()},
                   {"triangles", scene.head.triangles.size()}};
    out["userTufts"] = project.tufts.size();
    nlohmann::ordered_json fills = nlohmann::ordered_json::array();
    for (const FillSummary& fill : scene.hairstyle.fills) {
      const Fill* source = project.findFill(fill.fillId);
      fills.push_back({{"id", fill.fillId},
                       {"name", source ? source->name : std::string()},
                       {"around", fill.around},
                       {"crown", fill.crown},
                       {"neck", fill.neck}});
    }
    out["fills"] = fills;
    out["totalTufts"] = scene.hairstyle.tufts.size();
    out["points"] = scene.mesh.vertexCount();
    out["triangles"] = scene.mesh.triangleCount();
    if (bounds.empty()) {
      out["bounds"] = nullptr;
    } else {
      out["bounds"] = {{"min", {bounds.min.x, bounds.min.y, bounds.min.z}},
                       {"max", {bounds.max.x, bounds.max.y, bounds.max.z}}};
    }
    // A tuft of R rings of M sides has R M + 2 points: what an exporter or a budget counts with.
    const int sides = project.settings.sweep.sides;
    std::size_t rings = 0;
    for (const TuftRange& range : scene.mesh.tufts) rings += (range.vertexCount - 2) / sides;
    out["sides"] = sides;
    out["rings"] = rings;
    // Hair inside the head (tuft/inside.h): vertices deeper in it than their tube's radius.
    nlohmann::ordered_json insideTufts = nlohmann::ordered_json::array();
    for (const TuftInside& t : inside.tufts)
      insideTufts.push_back({{"id", t.tuftId},
                             {"points", t.inside},
                             {"worstDepth", t.worstDepth},
                             {"worstArcFraction", t.worstArcFraction}});
    out["inside"] = {{"points", inside.inside},
                     {"fraction", inside.fraction()},
                     {"worstDepth", inside.worstDepth},
                     {"tufts", insideTufts}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }

  std::cout << "project:     " << printable(project.name) << " (" << printable(options.project)
            << ")\n";
  std::cout << "head:        " << headDescription(project.head) << "\n";
  std::cout << "user tufts:  " << project.tufts.size() << "\n";
  if (!project.groups.empty()) // only with groups: the output of other projects as before
    std::cout << "groups:      " << project.groups.size() << "\n";
  std::cout << "fills:       " << scene.hairstyle.fills.size() << "\n";
  for (const FillSummary& fill : scene.hairstyle.fills) {
    const Fill* source = project.findFill(fill.fillId);
    std::cout << "  fill " << fill.fillId;
    if (source && !source->name.empty()) std::cout << " \"" << printable(source->name) << "\"";
    std::cout << ": N=" << fill.around << " crown=" << fill.crown << " neck=" << fill.neck << "\n";
  }
  std::cout << "total tufts: " << scene.hairstyle.tufts.size() << "\n";
  std::cout << "points:      " << scene.mesh.vertexCount() << "\n";
  std::cout << "triangles:   " << scene.mesh.triangleCount() << "\n";
  if (bounds.empty()) {
    std::cout << "bounds:      empty\n";
  } else {
    std::cout << "bounds:      x " << formatNumber(bounds.min.x, 6) << " .. "
              << formatNumber(bounds.max.x, 6) << ", y " << formatNumber(bounds.min.y, 6) << " .. "
              << formatNumber(bounds.max.y, 6) << ", z " << formatNumber(bounds.min.z, 6) << " .. "
              << formatNumber(bounds.max.z, 6) << "\n";
  }
  if (inside.inside == 0) {
    std::cout << "inside head: none\n";
  } else {
    std::cout << "inside head: " << formatNumber(100.0 * inside.fraction(), 3)
              << "% of the points (" << inside.inside << " in " << inside.tufts.size()
              << (inside.tufts.size() == 1 ? " tuft" : " tufts") << "), up to "
              << formatNumber(inside.worstDepth, 3) << " deeper than the tube's radius\n";
  }
  return 0;
}

ExitStatus runBake(const BakeOptions& options) {
  // Before any work, what could not be written anyway; no output replaces an input.
  CommandInputs inputs;
  inputs.add(options.project, "the project");
  checkOutputPath(options.output);
  const Project project = loadProject(options.project);
  vtk::declareHeadFiles(inputs, project.head,
                        std::filesystem::path(options.project).parent_path().string());
  checkOutputPath(options.output);
  const std::filesystem::path folder = std::filesystem::path(options.project).parent_path();

  const std::string projectDir = folder.empty() ? "." : folder.string();
  // Checked before the work: a head file the baked project could not name is refused.
  const Project relocated = relocateProject(project, projectDir, options.output);
  const HeadMesh head = vtk::loadHead(project.head, projectDir);
  const Project baked = bakeAllFills(relocated, HeadSurface(head));
  saveProject(baked, options.output);
  std::cout << "wrote " << printable(options.output) << ": " << baked.tufts.size() << " tufts, "
            << project.fills.size() << " fills baked\n";
  return 0;
}

} // namespace tuft::cli
