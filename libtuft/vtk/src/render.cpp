#include "tuft/vtk/render.h"

#include "tuft/error.h"
#include "tuft/vtk/head_io.h"
#include "tuft/vtk/look.h"
#include "tuft/vtk/polydata.h"
#include "tuft/vtk/toon.h"
#include "tuft/vtk/writers.h"

#include <vtkActor.h>
#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string_view>
#include <thread>

// Last: Xlib's macros (Bool, Status, None, ...) must not reach the VTK headers.
#include <X11/Xlib.h>

namespace tuft::vtk {

namespace {

constexpr int kMaxPictureSide = 8192;

void checkOptions(const RenderOptions& options) {
  if (options.width < 1 || options.width > kMaxPictureSide || options.height < 1 ||
      options.height > kMaxPictureSide) {
    throw InvalidInput("picture size " + std::to_string(options.width) + "x" +
                       std::to_string(options.height) + " is outside 1..." +
                       std::to_string(kMaxPictureSide) + " pixels per side");
  }
  const std::vector<std::string> styles = renderStyles();
  if (std::find(styles.begin(), styles.end(), options.style) == styles.end()) {
    std::string names;
    for (const std::string& s : styles) names += (names.empty() ? "" : ", ") + s;
    throw InvalidInput("render style \"" + options.style + "\" is unknown; use one of " + names);
  }
  standardView(options.view);
}

void extendBounds(std::array<double, 6>& total, const double* b) {
  for (int axis = 0; axis < 3; ++axis) {
    total[2 * axis] = std::min(total[2 * axis], b[2 * axis]);
    total[2 * axis + 1] = std::max(total[2 * axis + 1], b[2 * axis + 1]);
  }
}

// The picture as 8-bit RGB, whatever RGB(A) layout it came in.
vtkSmartPointer<vtkImageData> rgbOf(vtkImageData* image, const std::string& what) {
  if (!image || image->GetScalarType() != VTK_UNSIGNED_CHAR ||
      (image->GetNumberOfScalarComponents() != 3 && image->GetNumberOfScalarComponents() != 4)) {
    throw InvalidInput(what + ": not an 8-bit RGB or RGBA picture");
  }
  if (image->GetNumberOfScalarComponents() == 3) return image;
  auto extract = vtkSmartPointer<vtkImageExtractComponents>::New();
  extract->SetInputData(image);
  extract->SetComponents(0, 1, 2);
  extract->Update();
  vtkSmartPointer<vtkImageData> rgb = extract->GetOutput();
  return rgb;
}

} // namespace

std::vector<std::string> renderStyles() {
  return {"shaded", "flat", "wireframe", "toon"};
}

namespace {

// Opens the X display named by $DISPLAY, or says why not. A server that has just lost its
// last client resets itself (Xvfb and xvfb-run do, unless -noreset) and refuses connections
// for a moment, so a refusal is retried briefly.
Display* openDisplay(std::string* why) {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) {
    if (why) *why = "no X display (DISPLAY is not set)";
    return nullptr;
  }
  for (int attempt = 0;; ++attempt) {
    if (Display* display = XOpenDisplay(nullptr)) return display;
    if (attempt == 4) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50 << attempt)); // 0.75 s in all
  }
  if (why) *why = std::string("cannot open the X display \"") + name + "\"";
  return nullptr;
}

// Closes the display when the render is done.
struct DisplayConnection {
  Display* display = nullptr;
  ~DisplayConnection() {
    if (display) XCloseDisplay(display);
  }
};

} // namespace

bool displayAvailable(std::string* why) {
  Display* display = openDisplay(why);
  if (!display) return false;
  XCloseDisplay(display);
  return true;
}

vtkSmartPointer<vtkImageData> renderScene(const HeadMesh& head, vtkPolyData* hair,
                                          const RenderOptions& options) {
  checkOptions(options);
  const StandardView& view = standardView(options.view);

  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> bounds{inf, -inf, inf, -inf, inf, -inf};

  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  const bool toon = options.style == "toon";
  const ToonOptions toonOptions;

  if (options.showHead && !head.triangles.empty()) {
    // headToPolyData carries smooth point normals, so the scalp shades without facets.
    vtkSmartPointer<vtkPolyData> headData = headToPolyData(head);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(headData);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    applyHeadMaterial(actor->GetProperty());
    renderer->AddActor(actor);
    if (toon) {
      applyToonShading(actor, toonOptions);
      renderer->AddActor(makeOutlineActor(headData, options.width, options.height, toonOptions));
    }
    extendBounds(bounds, headData->GetBounds());
  }

  if (hair && hair->GetNumberOfCells() > 0) {
    vtkSmartPointer<vtkPolyData> drawnHair = hair;
    if (toon && !hair->GetPointData()->GetNormals()) {
      // The outline is pushed out along point normals; unsplit ones keep the shell closed.
      auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
      normals->SetInputData(hair);
      normals->SplittingOff();
      normals->Update();
      drawnHair = normals->GetOutput();
    }
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(drawnHair);
    vtkDataArray* colors = hair->GetPointData()->GetArray(arrays::kColors);
    if (colors && colors->GetDataType() == VTK_UNSIGNED_CHAR &&
        colors->GetNumberOfComponents() == 3) {
      useTuftColors(mapper);
    } else {
      mapper->ScalarVisibilityOff();
    }
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    applyHairMaterial(property);
    if (options.style == "flat") property->SetInterpolationToFlat();
    if (options.style == "wireframe") property->SetRepresentationToWireframe();
    renderer->AddActor(actor);
    if (toon) {
      applyToonShading(actor, toonOptions);
      renderer->AddActor(makeOutlineActor(drawnHair, options.width, options.height, toonOptions));
    }
    extendBounds(bounds, hair->GetBounds());
  }

  if (!(bounds[0] <= bounds[1])) {
    throw InvalidInput("nothing to render: no hair" +
                       std::string(options.showHead ? " and an empty head" : " and no head"));
  }

  // Only now touch the window: without an X server VTK would abort the process. The window
  // uses this connection rather than opening its own, so the server cannot reset between the
  // check and the render.
  std::string why;
  DisplayConnection connection{openDisplay(&why)};
  if (!connection.display) throw IoError("cannot render: " + why);

  applyBackground(renderer);
  applyLights(renderer);
  if (options.frameBounds) {
    aimCamera(renderer, view, options.frameBounds->data());
    extendBounds(bounds, options.frameBounds->data());
  } else {
    aimCamera(renderer, view, bounds.data());
  }
  renderer->ResetCameraClippingRange(bounds.data());

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetDisplayId(connection.display);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // multisampling differs between drivers: keep pictures exact
  window->SetSize(options.width, options.height);
  window->AddRenderer(renderer);
  window->Render();

  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  window->Finalize();
  return image;
}

vtkSmartPointer<vtkImageData> renderHairstyle(const HeadMesh& head, const HairMesh& hair,
                                              const RenderOptions& options) {
  vtkSmartPointer<vtkPolyData> polyData = hairToPolyData(hair, "");
  polyData->GetPointData()->AddArray(tuftColors(hair));
  return renderScene(head, polyData, options);
}

void writePng(vtkImageData* image, const std::string& path) {
  if (!image) throw InvalidInput("cannot write " + path + ": no picture");
  // Encoded into memory, written by the atomic writer: libpng writing a file itself prints
  // its own warning on a failed write ("libpng warning: Write Error") and loses the error.
  checkOutputPath(path);
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  runCatchingVtkErrors(writer, "cannot write " + path, [&] {
    writer->Write();
    return writer->GetErrorCode() == 0 && writer->GetResult() != nullptr;
  });
  vtkUnsignedCharArray* bytes = writer->GetResult();
  writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                             static_cast<std::size_t>(bytes->GetNumberOfValues())));
}

// readPng is in png_read.cpp (libpng under its own error handling).

ImageComparison compareImages(vtkImageData* image, const std::string& baselinePng,
                              double threshold) {
  vtkSmartPointer<vtkImageData> baseline = readPng(baselinePng);
  return compareImages(image, baseline, threshold);
}

ImageComparison compareImages(vtkImageData* image, vtkImageData* baseline, double threshold) {
  vtkSmartPointer<vtkImageData> test = rgbOf(image, "picture");
  vtkSmartPointer<vtkImageData> valid = rgbOf(baseline, "baseline");
  ImageComparison result;
  result.threshold = threshold;
  int dims[3];
  test->GetDimensions(dims);
  result.width = dims[0];
  result.height = dims[1];
  valid->GetDimensions(dims);
  result.baselineWidth = dims[0];
  result.baselineHeight = dims[1];
  if (result.width != result.baselineWidth || result.height != result.baselineHeight) {
    result.error = std::numeric_limits<double>::infinity();
    result.passed = false;
    return result;
  }
  // vtkTesting's legacy metric: vtkImageDifference as constructed (pixel threshold, averaging
  // and the two-pixel shift allowance at their defaults), judged by the thresholded error.
  auto difference = vtkSmartPointer<vtkImageDifference>::New();
  difference->SetInputData(test);
  difference->SetImageData(valid);
  runCatchingVtkErrors(difference, "cannot compare pictures", [&] {
    difference->Update();
    return true;
  });
  result.error = difference->GetThresholdedError();
  result.passed = result.error <= threshold;
  return result;
}

} // namespace tuft::vtk
