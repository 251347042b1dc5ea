//! \file fillpreview.cpp
//! The fill panel's preview of a span in the 3D view (fillpreview.h) and the panel's words
//! for the generator's messages.

#include "fillpreview.h"

#include "tuft/error.h"

#include <QRegularExpression>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <glm/geometric.hpp>

#include <vector>

namespace tuft::modeler {

namespace {

constexpr double kSpanColor[3] = {0.25, 0.85, 0.55};
constexpr double kWarningColor[3] = {1.0, 0.22, 0.18};

// Each point moved `lift` further from `center` along its ray (the scalp's outward side).
vtkSmartPointer<vtkPoints> liftedPoints(const std::vector<Vec3>& points, const Vec3& center,
                                        double lift) {
  auto out = vtkSmartPointer<vtkPoints>::New();
  out->SetDataTypeToDouble();
  out->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 ray = points[i] - center;
    const double length = glm::length(ray);
    const Vec3 p = length > 0.0 ? points[i] + (lift / length) * ray : points[i];
    out->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
  }
  return out;
}

} // namespace

FillPreview::FillPreview(vtkRenderer* renderer)
    : renderer_(renderer), arc_(vtkSmartPointer<vtkPolyData>::New()),
      roots_(vtkSmartPointer<vtkPolyData>::New()), arcActor_(vtkSmartPointer<vtkActor>::New()),
      rootsActor_(vtkSmartPointer<vtkActor>::New()), text_(vtkSmartPointer<vtkTextActor>::New()) {
  auto arcMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  arcMapper->SetInputData(arc_);
  arcMapper->ScalarVisibilityOff();
  arcActor_->SetMapper(arcMapper);
  arcActor_->PickableOff();
  arcActor_->GetProperty()->SetLineWidth(4);
  arcActor_->GetProperty()->LightingOff();

  // Ghost roots: small translucent spheres, one size for all.
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(8);
  auto rootsMapper = vtkSmartPointer<vtkGlyph3DMapper>::New();
  rootsMapper->SetSourceConnection(sphere->GetOutputPort());
  rootsMapper->SetInputData(roots_);
  rootsMapper->ScalingOn();
  rootsMapper->SetScaleModeToNoDataScaling();
  rootsMapper->ScalarVisibilityOff();
  rootsActor_->SetMapper(rootsMapper);
  rootsActor_->PickableOff();
  rootsActor_->GetProperty()->SetOpacity(0.6);
  rootsActor_->GetProperty()->SetAmbient(0.4);

  text_->GetTextProperty()->SetFontSize(16);
  text_->GetTextProperty()->SetColor(kWarningColor[0], kWarningColor[1], kWarningColor[2]);
  text_->GetTextProperty()->SetBold(true);
  text_->SetDisplayPosition(12, 12);
  text_->PickableOff();

  for (vtkProp* prop : {static_cast<vtkProp*>(arcActor_), static_cast<vtkProp*>(rootsActor_),
                        static_cast<vtkProp*>(text_)}) {
    prop->VisibilityOff();
    renderer_->AddViewProp(prop);
  }
}

FillPreview::~FillPreview() {
  renderer_->RemoveViewProp(arcActor_);
  renderer_->RemoveViewProp(rootsActor_);
  renderer_->RemoveViewProp(text_);
}

void FillPreview::show(const FillSpanPreview& preview, const Vec3& center, double headSize) {
  const double lift = FillPreview::lift(headSize);
  arc_->Initialize();
  arc_->SetPoints(liftedPoints(preview.arc, center, lift));
  auto line = vtkSmartPointer<vtkCellArray>::New();
  if (preview.arc.size() >= 2) {
    line->InsertNextCell(static_cast<vtkIdType>(preview.arc.size()));
    for (std::size_t i = 0; i < preview.arc.size(); ++i)
      line->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  arc_->SetLines(line);
  arc_->Modified();
  roots_->Initialize();
  roots_->SetPoints(liftedPoints(preview.roots, center, lift));
  roots_->Modified();
  static_cast<vtkGlyph3DMapper*>(rootsActor_->GetMapper())->SetScaleFactor(0.008 * headSize);

  warning_ = preview.face.any();
  // Short, for one line in the corner of the view; the panel says more (faceCrossingText).
  warningText_ = !warning_                    ? QString()
                 : preview.face.belowHairline ? tr("Warning: this fill grows tufts on the face")
                                              : tr("Warning: this fill runs across the face");
  const double* color = warning_ ? kWarningColor : kSpanColor;
  arcActor_->GetProperty()->SetColor(color[0], color[1], color[2]);
  rootsActor_->GetProperty()->SetColor(color[0], color[1], color[2]);
  text_->SetInput(warningText_.toUtf8().constData());
  arcActor_->SetVisibility(preview.arc.size() >= 2);
  rootsActor_->SetVisibility(!preview.roots.empty());
  text_->SetVisibility(warning_);
  shown_ = true;
}

void FillPreview::hide() {
  arcActor_->VisibilityOff();
  rootsActor_->VisibilityOff();
  text_->VisibilityOff();
  shown_ = false;
  warning_ = false;
  warningText_.clear();
}

vtkPolyData* FillPreview::arc() const {
  return arc_;
}

vtkPolyData* FillPreview::roots() const {
  return roots_;
}

QString fillRefusal(const Project& project, const HeadSurface& head, const Fill& fill) {
  const Tuft* start = project.findTuft(fill.start);
  const Tuft* end = project.findTuft(fill.end);
  if (!start || !end) return {};
  try {
    generateFill(fill, *start, *end, head, project.settings);
  } catch (const InvalidInput& e) {
    return panelFillMessage(QString::fromStdString(e.what()));
  }
  return {};
}

QString faceCrossingText(const FaceCrossing& face) {
  if (face.belowHairline)
    return FillPreview::tr(
        "This fill runs over the face: its tufts would grow on the face, where no hair "
        "grows (eq. 8). Choose the other Direction if you meant the back of the head.");
  if (face.acrossFace)
    return FillPreview::tr(
        "This fill runs across the face, from one side of the head to the other: its "
        "tufts would cover the forehead. Choose the other Direction if you meant the "
        "back of the head.");
  return {};
}

QString panelFillMessage(const QString& message) {
  QString text = message;
  // expandHairstyle names the fill by its place in the project: the panel shows that fill.
  text.remove(QRegularExpression("^fills\\[\\d+\\]: "));
  text.replace(QRegularExpression("\\bT_A\\b"), FillPreview::tr("Start tuft"));
  text.replace(QRegularExpression("\\bT_B\\b"), FillPreview::tr("End tuft"));
  text.replace("or set resample", FillPreview::tr("or tick Resample to one point count"));
  text.replace(QRegularExpression("\\bmW\\b"), "m_W");
  text.replace(QRegularExpression("\\bmU\\b"), "m_U");
  text.replace(QRegularExpression("\\bmD\\b"), "m_D");
  return text;
}

} // namespace tuft::modeler
