#include "tuft/vtk/look.h"

#include "tuft/error.h"
#include "tuft/vtk/polydata.h"

#include <vtkCamera.h>
#include <vtkLightKit.h>
#include <vtkSmartPointer.h>

namespace tuft::vtk {

const std::vector<StandardView>& standardViews() {
  // cos 15 deg sin 45 deg = 0.6830127, sin 15 deg = 0.2588190: 45 degrees round from the front
  // towards the head's left (+X), 15 degrees above.
  static const std::vector<StandardView> views{
      {"front", {0, -1, 0}, {0, 0, 1}},
      {"back", {0, 1, 0}, {0, 0, 1}},
      {"left", {1, 0, 0}, {0, 0, 1}},
      {"right", {-1, 0, 0}, {0, 0, 1}},
      {"top", {0, 0, 1}, {0, 1, 0}},
      {"three-quarter", {0.6830127, -0.6830127, 0.2588190}, {0, 0, 1}},
  };
  return views;
}

std::vector<std::string> renderViews() {
  std::vector<std::string> names;
  for (const StandardView& view : standardViews()) names.push_back(view.name);
  return names;
}

const StandardView* findStandardView(const std::string& name) {
  for (const StandardView& view : standardViews()) {
    if (view.name == name) return &view;
  }
  return nullptr;
}

const StandardView& standardView(const std::string& name) {
  if (const StandardView* view = findStandardView(name)) return *view;
  std::string names;
  for (const std::string& v : renderViews()) names += (names.empty() ? "" : ", ") + v;
  throw InvalidInput("render view \"" + name + "\" is unknown; use one of " + names);
}

void aimCamera(vtkRenderer* renderer, const StandardView& view, const double bounds[6]) {
  vtkCamera* camera = renderer->GetActiveCamera();
  const double center[3] = {(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                            (bounds[4] + bounds[5]) / 2};
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0] + view.towardsCamera[0], center[1] + view.towardsCamera[1],
                      center[2] + view.towardsCamera[2]);
  camera->SetViewUp(view.up.data());
  camera->SetViewAngle(30);
  // Fits the bounding sphere of the bounds, whatever the view.
  renderer->ResetCamera(bounds);
  camera->Zoom(1.15);
}

void applyBackground(vtkRenderer* renderer) {
  renderer->GradientBackgroundOn();
  renderer->SetBackground(kBackgroundBottom[0], kBackgroundBottom[1], kBackgroundBottom[2]);
  renderer->SetBackground2(kBackgroundTop[0], kBackgroundTop[1], kBackgroundTop[2]);
}

void applyLights(vtkRenderer* renderer) {
  renderer->AutomaticLightCreationOff();
  renderer->RemoveAllLights();
  auto lights = vtkSmartPointer<vtkLightKit>::New();
  lights->AddLightsToRenderer(renderer);
}

void applyHeadMaterial(vtkProperty* property) {
  property->SetColor(kSkinColor[0], kSkinColor[1], kSkinColor[2]);
  property->SetAmbient(0.1);
  property->SetDiffuse(0.9);
  property->SetSpecular(0.05);
}

void applyHairMaterial(vtkProperty* property) {
  property->SetColor(kDefaultHairColor[0], kDefaultHairColor[1], kDefaultHairColor[2]);
  property->SetAmbient(0.15);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.25);
  property->SetSpecularPower(30);
}

void useTuftColors(vtkPolyDataMapper* mapper) {
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(arrays::kColors);
  mapper->SetColorModeToDirectScalars();
}

} // namespace tuft::vtk
