#include "outside_warning.h"

#include "hairview.h"

#include <QCoreApplication>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace tuft::modeler {

OutsideWarning::OutsideWarning(HairView* view) {
  // A renderer of its own on the view's top layer, with the view's camera: the marks are
  // drawn over the head (a piece inside the head is hidden by it otherwise) and over the
  // stroke's own line.
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetLayer(1);
  renderer_->InteractiveOff();
  renderer_->SetActiveCamera(view->renderer()->GetActiveCamera());
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  mapper->ScalarVisibilityOff();
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  actor_->PickableOff();
  actor_->GetProperty()->SetColor(kColor[0], kColor[1], kColor[2]);
  actor_->GetProperty()->SetLineWidth(kLineWidth);
  actor_->GetProperty()->LightingOff();
  actor_->VisibilityOff();
  renderer_->AddActor(actor_);
  view->renderer()->GetRenderWindow()->AddRenderer(renderer_);
}

OutsideWarning::~OutsideWarning() {
  if (vtkRenderWindow* window = renderer_->GetRenderWindow()) window->RemoveRenderer(renderer_);
}

void OutsideWarning::show(const std::vector<Vec3>& points,
                          const std::vector<StrokeEntry>& entries) {
  entries_.clear();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  auto coordinates = vtkSmartPointer<vtkPoints>::New();
  coordinates->SetDataTypeToDouble();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const StrokeEntry& entry : entries) {
    if (entry.segment + 1 >= points.size()) continue;
    const Vec3& a = points[entry.segment];
    const Vec3& b = points[entry.segment + 1];
    const vtkIdType first = coordinates->InsertNextPoint(a.x, a.y, a.z);
    coordinates->InsertNextPoint(b.x, b.y, b.z);
    const vtkIdType line[2] = {first, first + 1};
    lines->InsertNextCell(2, line);
    entries_.push_back(entry);
  }
  data->SetPoints(coordinates);
  data->SetLines(lines);
  static_cast<vtkPolyDataMapper*>(actor_->GetMapper())->SetInputData(data);
  actor_->SetVisibility(!entries_.empty());
}

void OutsideWarning::hide() {
  show({}, {});
}

QString OutsideWarning::message(const std::vector<StrokeEntry>& entries,
                                const std::optional<double>& keepOutside) {
  if (entries.empty()) return {};
  double deepest = 0;
  for (const StrokeEntry& e : entries) deepest = std::max(deepest, e.depth);
  const auto tr = [](const char* text) {
    return QCoreApplication::translate("OutsideWarning", text);
  };
  // Points are numbered from 1, as in the tuft panel.
  QString where = entries.size() == 1 ? tr("between points %1 and %2")
                                            .arg(entries.front().segment + 1)
                                            .arg(entries.front().segment + 2)
                                      : tr("in %1 places, first between points %2 and %3")
                                            .arg(entries.size())
                                            .arg(entries.front().segment + 1)
                                            .arg(entries.front().segment + 2);
  QString text = tr("The stroke enters the head %1 (%2 deep)")
                     .arg(where)
                     .arg(QString::number(deepest, 'g', 2));
  if (keepOutside)
    text += tr(": Keep outside lifts its hair %1 clear of the head").arg(*keepOutside);
  else
    text += tr(": its hair is inside the head there");
  return text;
}

} // namespace tuft::modeler
