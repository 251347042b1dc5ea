//! \file hairview.cpp
//! The modeler's 3D view: its actors (head, hair and its coarse level of detail, the
//! selection's outline, handles, draft, projection plane), the toon look and the camera. Rays,
//! picks and the input handed to the tools are in hairview_input.cpp.

#include "hairview.h"

#include "tuft/vtk/look.h"
#include "tuft/vtk/polydata.h"

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGlyph3DMapper.h>
#include <vtkIdTypeArray.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkIntArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace tuft::modeler {

namespace {

// The look of head and hair, background and lights is tuft/vtk/look.h, shared with
// `tuft render`; these are the modeler's own overlays.
constexpr tuft::vtk::Rgb kHighlightColor{1.0, 0.62, 0.15};
// The selection's outline, in pixels: wider than the toon outline (2 px) so that it shows
// around it.
constexpr double kSelectionOutlineWidth = 4.0;
constexpr tuft::vtk::Rgb kPreviewColor{0.45, 0.75, 1.0};
constexpr std::array<unsigned char, 3> kRootHandle{230, 50, 50};
constexpr std::array<unsigned char, 3> kPointHandle{255, 215, 60};
constexpr std::array<unsigned char, 3> kActiveHandle{255, 255, 255};
constexpr std::array<unsigned char, 3> kDraftPoint{60, 200, 255};

// The trackball camera without VTK's one-letter keys ('e' and 'q' would quit the whole
// application, 'w' and 's' would change every actor, 'p' would pick): the modeler's keys
// are its own.
class CameraStyle : public vtkInteractorStyleTrackballCamera {
public:
  static CameraStyle* New();
  vtkTypeMacro(CameraStyle, vtkInteractorStyleTrackballCamera) void OnChar() override {}
  void OnKeyPress() override {}
  void OnKeyRelease() override {}
};
vtkStandardNewMacro(CameraStyle);

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data, const tuft::vtk::Rgb& color) {
  vtkSmartPointer<vtkActor> actor = makeActor(data);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  return actor;
}

// Spheres at points, coloured per point.
vtkSmartPointer<vtkActor> makeGlyphActor() {
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  auto mapper = vtkSmartPointer<vtkGlyph3DMapper>::New();
  mapper->SetSourceConnection(sphere->GetOutputPort());
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  // One size for every handle: ScaleFactor alone (scaling off would ignore it).
  mapper->ScalingOn();
  mapper->SetScaleModeToNoDataScaling();
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("Colors");
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->PickableOff();
  actor->GetProperty()->SetAmbient(0.3);
  return actor;
}

vtkSmartPointer<vtkPolyData> pointsData(const std::vector<Vec3>& points,
                                        const std::vector<std::array<unsigned char, 3>>& colors) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  auto coordinates = vtkSmartPointer<vtkPoints>::New();
  coordinates->SetDataTypeToDouble();
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetName("Colors");
  rgb->SetNumberOfComponents(3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    coordinates->InsertNextPoint(points[i].x, points[i].y, points[i].z);
    rgb->InsertNextTypedTuple(colors[i].data());
  }
  data->SetPoints(coordinates);
  data->GetPointData()->AddArray(rgb);
  return data;
}

vtkSmartPointer<vtkPolyData> polylineData(const std::vector<Vec3>& points) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  auto coordinates = vtkSmartPointer<vtkPoints>::New();
  coordinates->SetDataTypeToDouble();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  if (points.size() >= 2) {
    lines->InsertNextCell(static_cast<vtkIdType>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) {
      coordinates->InsertNextPoint(points[i].x, points[i].y, points[i].z);
      lines->InsertCellPoint(static_cast<vtkIdType>(i));
    }
  }
  data->SetPoints(coordinates);
  data->SetLines(lines);
  return data;
}

} // namespace

HairView::HairView(QWidget* parent) : QVTKOpenGLNativeWidget(parent) {
  QElapsedTimer made;
  made.start();
  startTime_ = made.msecsSinceReference();
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(320, 240);

  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // Exact pictures for the screenshot tests: multisampling differs between drivers.
  window->SetMultiSamples(0);
  window->SetNumberOfLayers(2);
  setRenderWindow(window);

  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  // The background and the lights of `tuft render`: the view looks like the CLI's pictures.
  tuft::vtk::applyBackground(renderer_);
  tuft::vtk::applyLights(renderer_);
  window->AddRenderer(renderer_);

  // Handles and the control polygon are drawn over everything, so that they can be grabbed
  // wherever the tuft is.
  overlay_ = vtkSmartPointer<vtkRenderer>::New();
  overlay_->SetLayer(1);
  overlay_->InteractiveOff();
  overlay_->SetActiveCamera(renderer_->GetActiveCamera());
  tuft::vtk::applyLights(overlay_);
  window->AddRenderer(overlay_);

  auto style = vtkSmartPointer<CameraStyle>::New();
  style->SetDefaultRenderer(renderer_);
  interactor()->SetInteractorStyle(style);

  headData_ = vtkSmartPointer<vtkPolyData>::New();
  headActor_ = makeActor(headData_);
  headMapper_ = static_cast<vtkPolyDataMapper*>(headActor_->GetMapper());
  tuft::vtk::applyHeadMaterial(headActor_->GetProperty());
  // The coarse head, drawn with the coarse hair (frameStarting); decimated once per head.
  headLodFilter_ = vtkSmartPointer<CoarseHeadFilter>::New();
  headLodFilter_->SetInputData(headData_);
  headLodMapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
  headLodMapper_->SetInputConnection(headLodFilter_->GetOutputPort());
  headLodMapper_->ScalarVisibilityOff();
  renderer_->AddActor(headActor_);

  hairData_ = vtkSmartPointer<vtkPolyData>::New();
  fullHair_ = hairData_;
  hairActor_ = makeActor(hairData_);
  hairMapper_ = static_cast<vtkPolyDataMapper*>(hairActor_->GetMapper());
  // The document's hair carries its tufts' colours (Document adds tuftColors).
  tuft::vtk::useTuftColors(hairMapper_);
  tuft::vtk::applyHairMaterial(hairActor_->GetProperty());
  // The coarse level of detail, drawn by the same actor (its material and toon shaders) while
  // the camera moves and a full frame is too slow (frameStarting).
  lodFilter_ = vtkSmartPointer<CoarseHairFilter>::New();
  lodFilter_->SetInputData(hairData_);
  lodMapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
  lodMapper_->SetInputConnection(lodFilter_->GetOutputPort());
  lodMapper_->ScalarVisibilityOff();
  tuft::vtk::useTuftColors(lodMapper_);
  renderer_->AddActor(hairActor_);
  interactor()->SetDesiredUpdateRate(kInteractiveUpdateRate);

  // The selection is an outline around the selected tufts (the inverted hull of the toon
  // look, toon.h), so that their own colour stays in view.
  selectionOutline_.outlineWidth = kSelectionOutlineWidth;
  selectionOutline_.outlineColor = {kHighlightColor[0], kHighlightColor[1], kHighlightColor[2]};
  highlightActor_ =
      tuft::vtk::makeOutlineActor(vtkSmartPointer<vtkPolyData>::New(), 1, 1, selectionOutline_);
  renderer_->AddActor(highlightActor_);

  previewActor_ = makeActor(vtkSmartPointer<vtkPolyData>::New(), kPreviewColor);
  previewActor_->PickableOff();
  renderer_->AddActor(previewActor_);

  handleActor_ = makeGlyphActor();
  overlay_->AddActor(handleActor_);
  polygonActor_ = makeActor(vtkSmartPointer<vtkPolyData>::New(), {1.0, 0.85, 0.25});
  polygonActor_->PickableOff();
  polygonActor_->GetProperty()->SetLineWidth(2);
  polygonActor_->GetProperty()->LightingOff();
  overlay_->AddActor(polygonActor_);

  draftPointsActor_ = makeGlyphActor();
  overlay_->AddActor(draftPointsActor_);
  draftLineActor_ = makeActor(vtkSmartPointer<vtkPolyData>::New(), {0.25, 0.8, 1.0});
  draftLineActor_->PickableOff();
  draftLineActor_->GetProperty()->SetLineWidth(2);
  draftLineActor_->GetProperty()->LightingOff();
  overlay_->AddActor(draftLineActor_);

  headLocator_ = vtkSmartPointer<vtkStaticCellLocator>::New();
  hairLocator_ = vtkSmartPointer<vtkStaticCellLocator>::New();
  headPicker_ = vtkSmartPointer<vtkCellPicker>::New();
  headPicker_->PickFromListOn();
  headPicker_->AddPickList(headActor_);
  headPicker_->SetTolerance(0.0);
  headPicker_->AddLocator(headLocator_);
  tuftPicker_ = vtkSmartPointer<vtkCellPicker>::New();
  tuftPicker_->PickFromListOn();
  tuftPicker_->AddPickList(headActor_);
  tuftPicker_->AddPickList(hairActor_);
  tuftPicker_->SetTolerance(0.0);
  tuftPicker_->AddLocator(headLocator_);
  tuftPicker_->AddLocator(hairLocator_);

  planeRepresentation_ = vtkSmartPointer<vtkImplicitPlaneRepresentation>::New();
  // The plane alone: no outline box to grab or translate, free to turn past any bounds.
  planeRepresentation_->SetDrawOutline(0);
  planeRepresentation_->SetOutlineTranslation(0);
  planeRepresentation_->SetScaleEnabled(0);
  planeRepresentation_->SetOutsideBounds(1);
  planeRepresentation_->SetConstrainToWidgetBounds(0);
  planeRepresentation_->SetTubing(0);
  planeRepresentation_->SetPlaceFactor(1.0);
  planeRepresentation_->GetPlaneProperty()->SetOpacity(0.22);
  planeRepresentation_->GetPlaneProperty()->SetColor(0.3, 0.6, 1.0);
  planeRepresentation_->GetSelectedPlaneProperty()->SetOpacity(0.32);
  planeRepresentation_->GetEdgesProperty()->SetColor(0.3, 0.6, 1.0);
  planeRepresentation_->SetCropPlaneToBoundingBox(true);
  planeWidget_ = vtkSmartPointer<vtkImplicitPlaneWidget2>::New();
  planeWidget_->SetInteractor(interactor());
  planeWidget_->SetRepresentation(planeRepresentation_);
  planeWidget_->SetDefaultRenderer(renderer_);
  planeWidget_->SetCurrentRenderer(renderer_);
  auto turned = vtkSmartPointer<vtkCallbackCommand>::New();
  turned->SetClientData(this);
  turned->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* view = static_cast<HairView*>(client);
    // The plane always passes through the root: pushing or moving it only turns it.
    double normal[3];
    view->planeRepresentation_->GetNormal(normal);
    view->planeNormal_ = glm::normalize(Vec3(normal[0], normal[1], normal[2]));
    view->planeRepresentation_->SetOrigin(view->planeOrigin_.x, view->planeOrigin_.y,
                                          view->planeOrigin_.z);
    emit view->planeTurned(view->planeNormal_);
  });
  planeWidget_->AddObserver(vtkCommand::InteractionEvent, turned);
  planeWidget_->AddObserver(vtkCommand::EndInteractionEvent, turned);

  auto start = vtkSmartPointer<vtkCallbackCommand>::New();
  start->SetClientData(this);
  start->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<HairView*>(client)->updateToonViewport();
  });
  renderer_->AddObserver(vtkCommand::StartEvent, start);
  auto end = vtkSmartPointer<vtkCallbackCommand>::New();
  end->SetClientData(this);
  end->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<HairView*>(client)->frameFinished();
  });
  window->AddObserver(vtkCommand::EndEvent, end);

  auto starting = vtkSmartPointer<vtkCallbackCommand>::New();
  starting->SetClientData(this);
  starting->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<HairView*>(client)->frameStarting();
  });
  window->AddObserver(vtkCommand::StartEvent, starting);

  setStandardView("three-quarter");
}

HairView::~HairView() {
  planeWidget_->Off();
  planeWidget_->SetInteractor(nullptr);
}

void HairView::frameStarting() {
  // The interactor style sets the window's DesiredUpdateRate to the interactor's for a drag
  // and back to its StillUpdateRate after it: a frame at more than the still rate is one of
  // a camera move. It draws the coarse hair when a full frame is slower than that rate allows.
  vtkRenderWindow* window = renderWindow();
  const double rate = window->GetDesiredUpdateRate();
  const bool moving = rate > interactor()->GetStillUpdateRate();
  const bool coarse = levelOfDetail_ && moving && lastFullFrameSeconds_ * rate > 1.0;
  vtkPolyDataMapper* mapper = coarse ? lodMapper_.Get() : hairMapper_.Get();
  if (hairActor_->GetMapper() != mapper) hairActor_->SetMapper(mapper);
  vtkPolyDataMapper* headMapper = coarse ? headLodMapper_.Get() : headMapper_.Get();
  if (headActor_->GetMapper() != headMapper) headActor_->SetMapper(headMapper);
  if (hairOutline_) {
    hairOutline_->SetVisibility(!coarse);
    coarseOutline_->SetVisibility(coarse);
  }
  lastFrameCoarse_ = coarse;
  frameClock_.start();
}

void HairView::frameFinished() {
  if (!lastFrameCoarse_ && frameClock_.isValid()) {
    // The whole frame, the rasteriser's work included (Mesa draws when the frame is flushed).
    renderWindow()->WaitForCompletion();
    lastFullFrameSeconds_ = static_cast<double>(frameClock_.nsecsElapsed()) / 1e9;
  }
  if (firstFrame_ >= 0) return;
  // Only frames with something in them count (the first paint can come before the head).
  if (headData_->GetNumberOfCells() == 0 && hairData_->GetNumberOfCells() == 0) return;
  QElapsedTimer now;
  now.start();
  firstFrame_ = now.msecsSinceReference() - startTime_;
  emit firstFrame();
}

void HairView::setHead(vtkPolyData* head) {
  headData_->ShallowCopy(head);
  headData_->Modified();
  headLocator_->SetDataSet(headData_);
  headLocator_->BuildLocator();
  const double* b = headData_->GetBounds();
  const double diagonal = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                                    (b[5] - b[4]) * (b[5] - b[4]));
  handleRadius_ = std::max(1e-6, 0.012 * diagonal);
  static_cast<vtkGlyph3DMapper*>(handleActor_->GetMapper())->SetScaleFactor(handleRadius_);
  static_cast<vtkGlyph3DMapper*>(draftPointsActor_->GetMapper())->SetScaleFactor(handleRadius_);
}

namespace {

// The cells of `runs` ([first, last) cell ranges) of a cell array's offsets and connectivity,
// appended to `offsets` and `connectivity`.
template <typename Array>
void copyCellRuns(Array* offsetsIn, Array* connectivityIn,
                  const std::vector<std::pair<vtkIdType, vtkIdType>>& runs, vtkIdTypeArray* offsets,
                  vtkIdTypeArray* connectivity) {
  const auto* from = offsetsIn->GetPointer(0);
  const auto* points = connectivityIn->GetPointer(0);
  vtkIdType size = 0;
  for (const auto& [first, last] : runs) size += vtkIdType(from[last] - from[first]);
  vtkIdType cells = 0;
  for (const auto& [first, last] : runs) cells += last - first;
  offsets->SetNumberOfValues(cells + 1);
  connectivity->SetNumberOfValues(size);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* point = connectivity->GetPointer(0);
  vtkIdType at = 0;
  *offset++ = 0;
  for (const auto& [first, last] : runs) {
    for (vtkIdType c = first; c < last; ++c) *offset++ = at + vtkIdType(from[c + 1] - from[first]);
    const vtkIdType n = vtkIdType(from[last] - from[first]);
    std::copy(points + from[first], points + from[first] + n, point);
    point += n;
    at += n;
  }
}

} // namespace

vtkSmartPointer<vtkPolyData> withoutTufts(vtkPolyData* hair,
                                          const std::vector<std::int32_t>& hidden) {
  auto shown = vtkSmartPointer<vtkPolyData>::New();
  shown->SetPoints(hair->GetPoints());
  shown->GetPointData()->ShallowCopy(hair->GetPointData());
  vtkDataArray* ids = hair->GetCellData()->GetArray(tuft::vtk::arrays::kTuftId);
  vtkCellArray* polys = hair->GetPolys();
  if (!ids || !polys) return shown;
  // The runs of consecutive cells shown: a tuft's triangles are consecutive, so there are few.
  const vtkIdType cells = polys->GetNumberOfCells();
  std::vector<std::pair<vtkIdType, vtkIdType>> runs;
  std::int32_t current = 0;
  bool hiddenTuft = false;
  const auto* typedIds = vtkIntArray::SafeDownCast(ids); // as the bridge makes it
  for (vtkIdType cell = 0; cell < cells; ++cell) {
    const auto tuft = typedIds ? static_cast<std::int32_t>(typedIds->GetValue(cell))
                               : static_cast<std::int32_t>(ids->GetTuple1(cell));
    if (cell == 0 || tuft != current) {
      current = tuft;
      hiddenTuft = std::binary_search(hidden.begin(), hidden.end(), tuft);
    }
    if (hiddenTuft) continue;
    if (!runs.empty() && runs.back().second == cell)
      runs.back().second = cell + 1;
    else
      runs.emplace_back(cell, cell + 1);
  }
  vtkIdType count = 0;
  for (const auto& [first, last] : runs) count += last - first;
  // Their triangles, and their values of every cell array.
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  if (polys->IsStorage64Bit())
    copyCellRuns(polys->GetOffsetsArray64(), polys->GetConnectivityArray64(), runs, offsets,
                 connectivity);
  else
    copyCellRuns(polys->GetOffsetsArray32(), polys->GetConnectivityArray32(), runs, offsets,
                 connectivity);
  auto kept = vtkSmartPointer<vtkCellArray>::New();
  kept->SetData(offsets, connectivity);
  shown->SetPolys(kept);
  vtkCellData* in = hair->GetCellData();
  vtkCellData* out = shown->GetCellData();
  out->CopyAllocate(in, count);
  for (int a = 0; a < in->GetNumberOfArrays(); ++a) {
    vtkAbstractArray* source = in->GetAbstractArray(a);
    vtkAbstractArray* target =
        source->GetName() ? out->GetAbstractArray(source->GetName()) : nullptr;
    if (!target) continue;
    target->SetNumberOfTuples(count);
    vtkIdType at = 0;
    for (const auto& [first, last] : runs) {
      target->InsertTuples(at, last - first, first, source);
      at += last - first;
    }
  }
  return shown;
}

void HairView::setHair(vtkPolyData* hair) {
  fullHair_ = hair;
  showHair();
}

void HairView::showHair() {
  hairData_ = hiddenTufts_.empty() ? fullHair_ : withoutTufts(fullHair_, hiddenTufts_);
  hairMapper_->SetInputData(hairData_);
  lodFilter_->SetInputData(hairData_);
  if (hairOutline_)
    static_cast<vtkPolyDataMapper*>(hairOutline_->GetMapper())->SetInputData(hairData_);
  hairLocatorStale_ = true;
}

bool HairView::setHiddenTufts(std::vector<std::int32_t> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids == hiddenTufts_) return false;
  hiddenTufts_ = std::move(ids);
  showHair();
  return true;
}

void HairView::hairChanged() {
  // The hair's content changed: the copy without the hidden tufts is made again.
  if (!hiddenTufts_.empty())
    showHair();
  else
    hairLocatorStale_ = true;
}

void HairView::setPose(vtkPolyData* posed, const glm::dmat4& headPose) {
  if (posed) {
    if (!restHair_) restHair_ = fullHair_;
    if (fullHair_ != posed) setHair(posed);
    headPose_ = headPose;
  } else {
    if (restHair_) setHair(restHair_);
    restHair_ = nullptr;
    headPose_ = glm::dmat4(1.0);
  }
  applyHeadPose();
  updateVisibility();
}

void HairView::applyHeadPose() {
  // The head actor (and its toon outline) drawn through the pose; the identity leaves no
  // matrix, so that the rest frame is drawn as before the preview.
  vtkSmartPointer<vtkMatrix4x4> matrix;
  if (headPose_ != glm::dmat4(1.0)) {
    matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int row = 0; row < 4; ++row)
      for (int column = 0; column < 4; ++column)
        matrix->SetElement(row, column, headPose_[column][row]); // GLM is column-major
  }
  headActor_->SetUserMatrix(matrix);
  if (headOutline_) headOutline_->SetUserMatrix(matrix);
}

void HairView::setHighlight(const std::vector<const HairMesh*>& tufts) {
  auto* mapper = static_cast<vtkPolyDataMapper*>(highlightActor_->GetMapper());
  if (tufts.empty()) {
    mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
    return;
  }
  HairMesh merged;
  for (const HairMesh* t : tufts)
    if (t) appendTuft(merged, *t, t->tufts.empty() ? 0 : t->tufts.front().tuftId, Color{});
  mapper->SetInputData(tuft::vtk::hairToPolyData(merged, ""));
}

void HairView::setHandles(const std::vector<Vec3>& points, int active) {
  std::vector<std::array<unsigned char, 3>> colors(points.size(), kPointHandle);
  if (!colors.empty()) colors.front() = kRootHandle;
  if (active >= 0 && static_cast<std::size_t>(active) < colors.size())
    colors[active] = kActiveHandle;
  static_cast<vtkGlyph3DMapper*>(handleActor_->GetMapper())
      ->SetInputData(pointsData(points, colors));
  static_cast<vtkPolyDataMapper*>(polygonActor_->GetMapper())->SetInputData(polylineData(points));
  updateVisibility();
}

void HairView::setDraft(const std::vector<Vec3>& points, const HairMesh* preview) {
  std::vector<std::array<unsigned char, 3>> colors(points.size(), kDraftPoint);
  if (!colors.empty()) colors.front() = kRootHandle;
  static_cast<vtkGlyph3DMapper*>(draftPointsActor_->GetMapper())
      ->SetInputData(pointsData(points, colors));
  static_cast<vtkPolyDataMapper*>(draftLineActor_->GetMapper())->SetInputData(polylineData(points));
  auto* mapper = static_cast<vtkPolyDataMapper*>(previewActor_->GetMapper());
  if (preview && preview->triangleCount() > 0)
    mapper->SetInputData(tuft::vtk::hairToPolyData(*preview, ""));
  else
    mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
}

void HairView::placePlane() {
  const double h = planeSize_ / 2;
  double bounds[6] = {planeOrigin_.x - h, planeOrigin_.x + h, planeOrigin_.y - h,
                      planeOrigin_.y + h, planeOrigin_.z - h, planeOrigin_.z + h};
  planeRepresentation_->PlaceWidget(bounds);
  planeRepresentation_->SetOrigin(planeOrigin_.x, planeOrigin_.y, planeOrigin_.z);
  planeRepresentation_->SetNormal(planeNormal_.x, planeNormal_.y, planeNormal_.z);
}

void HairView::showPlane(const Vec3& origin, const Vec3& normal, double size) {
  planeOrigin_ = origin;
  planeNormal_ = glm::normalize(normal);
  planeSize_ = size;
  planeShown_ = true;
  placePlane();
  updateVisibility();
}

void HairView::hidePlane() {
  planeShown_ = false;
  updateVisibility();
}

Vec3 HairView::planeNormal() const {
  return planeNormal_;
}

void HairView::setPlaneNormal(const Vec3& normal) {
  if (glm::length(normal) == 0) return;
  planeNormal_ = glm::normalize(normal);
  planeRepresentation_->SetNormal(planeNormal_.x, planeNormal_.y, planeNormal_.z);
  planeRepresentation_->SetOrigin(planeOrigin_.x, planeOrigin_.y, planeOrigin_.z);
}

void HairView::updateVisibility() {
  headActor_->SetVisibility(headVisible_);
  if (headOutline_) headOutline_->SetVisibility(headVisible_);
  handleActor_->SetVisibility(handlesVisible_ && !posed());
  polygonActor_->SetVisibility(handlesVisible_ && !posed());
  highlightActor_->SetVisibility(!posed());
  // The widget's On/Off also connects and disconnects its event observers, so a hidden
  // plane cannot be grabbed.
  const bool plane = planeShown_ && planeVisible_;
  if (plane && !planeWidget_->GetEnabled()) planeWidget_->On();
  if (!plane && planeWidget_->GetEnabled()) planeWidget_->Off();
}

void HairView::setHeadVisible(bool visible) {
  headVisible_ = visible;
  updateVisibility();
}

void HairView::setHandlesVisible(bool visible) {
  handlesVisible_ = visible;
  updateVisibility();
}

void HairView::setPlaneVisible(bool visible) {
  planeVisible_ = visible;
  updateVisibility();
}

void HairView::setToon(bool toon) {
  if (toon == toon_) return;
  toon_ = toon;
  const int* size = renderWindow()->GetSize();
  if (toon_) {
    tuft::vtk::applyToonShading(headActor_, toonOptions_);
    tuft::vtk::applyToonShading(hairActor_, toonOptions_);
    headOutline_ = tuft::vtk::makeOutlineActor(headData_, size[0], size[1], toonOptions_);
    hairOutline_ = tuft::vtk::makeOutlineActor(hairData_, size[0], size[1], toonOptions_);
    // The coarse hair's outline, shown instead while the coarse hair is drawn.
    coarseOutline_ = tuft::vtk::makeOutlineActor(hairData_, size[0], size[1], toonOptions_);
    static_cast<vtkPolyDataMapper*>(coarseOutline_->GetMapper())
        ->SetInputConnection(lodFilter_->GetOutputPort());
    coarseOutline_->VisibilityOff();
    applyHeadPose();
    renderer_->AddActor(headOutline_);
    renderer_->AddActor(hairOutline_);
    renderer_->AddActor(coarseOutline_);
  } else {
    tuft::vtk::removeToonShading(headActor_);
    tuft::vtk::removeToonShading(hairActor_);
    renderer_->RemoveActor(headOutline_);
    renderer_->RemoveActor(hairOutline_);
    renderer_->RemoveActor(coarseOutline_);
    headOutline_ = nullptr;
    hairOutline_ = nullptr;
    coarseOutline_ = nullptr;
  }
  updateVisibility();
}

vtkIdType HairView::coarseHeadTriangles() const {
  vtkPolyData* coarse = headLodFilter_->GetOutput();
  return coarse ? coarse->GetNumberOfCells() : 0;
}

vtkPolyData* HairView::shownHead() const {
  return static_cast<vtkPolyDataMapper*>(headActor_->GetMapper())->GetInput();
}

vtkIdType HairView::coarseHairTriangles() const {
  vtkPolyData* coarse = lodFilter_->GetOutput();
  return coarse ? coarse->GetNumberOfCells() : 0;
}

HairView::OrbitTiming HairView::timeOrbit(int frames) {
  OrbitTiming timing;
  vtkRenderWindow* window = renderWindow();
  vtkCamera* camera = renderer_->GetActiveCamera();
  window->SetDesiredUpdateRate(interactor()->GetDesiredUpdateRate());
  for (int i = 0; i < frames; ++i) {
    QElapsedTimer clock;
    clock.start();
    camera->Azimuth(2.0);
    render();
    window->WaitForCompletion();
    timing.frameMs.push_back(static_cast<double>(clock.nsecsElapsed()) / 1e6);
    if (lastFrameCoarse_) ++timing.coarseFrames;
  }
  window->SetDesiredUpdateRate(interactor()->GetStillUpdateRate());
  camera->Azimuth(-2.0 * frames);
  render();
  return timing;
}

void HairView::setLevelOfDetail(bool on) {
  levelOfDetail_ = on;
  interactor()->SetDesiredUpdateRate(on ? kInteractiveUpdateRate
                                        : interactor()->GetStillUpdateRate());
}

void HairView::updateToonViewport() {
  const int* size = renderer_->GetSize();
  tuft::vtk::setOutlineViewport(highlightActor_, size[0], size[1], selectionOutline_);
  if (!toon_) return;
  tuft::vtk::setOutlineViewport(headOutline_, size[0], size[1], toonOptions_);
  tuft::vtk::setOutlineViewport(hairOutline_, size[0], size[1], toonOptions_);
  tuft::vtk::setOutlineViewport(coarseOutline_, size[0], size[1], toonOptions_);
}

void HairView::setStandardView(const std::string& view) {
  const tuft::vtk::StandardView* standard = tuft::vtk::findStandardView(view);
  if (!standard) return;
  double bounds[6] = {-1, 1, -1, 1, -1, 1};
  bool any = false;
  for (vtkPolyData* shown : {headData_.Get(), hairData_.Get()}) {
    if (!shown || shown->GetNumberOfPoints() == 0) continue;
    const double* b = shown->GetBounds();
    for (int axis = 0; axis < 3; ++axis) {
      bounds[2 * axis] = any ? std::min(bounds[2 * axis], b[2 * axis]) : b[2 * axis];
      bounds[2 * axis + 1] =
          any ? std::max(bounds[2 * axis + 1], b[2 * axis + 1]) : b[2 * axis + 1];
    }
    any = true;
  }
  tuft::vtk::aimCamera(renderer_, *standard, bounds);
  renderer_->ResetCameraClippingRange();
}

void HairView::resetView() {
  setStandardView("three-quarter");
}

vtkSmartPointer<vtkImageData> HairView::capture() {
  render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(renderWindow());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOn();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

void HairView::render() {
  renderScheduled_ = false;
  renderer_->ResetCameraClippingRange();
  renderWindow()->Render();
}

void HairView::scheduleRender() {
  if (renderScheduled_) return;
  renderScheduled_ = true;
  QTimer::singleShot(0, this, [this] {
    if (renderScheduled_) render();
  });
}

} // namespace tuft::modeler
