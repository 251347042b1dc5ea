//! \file hairview_input.cpp
//! The modeler's 3D view and the screen: view rays, the head and tuft under the pointer, the
//! screen position of a point, and the mouse and key events handed to the tools (ViewInput).

#include "hairview.h"

#include "tuft/vtk/polydata.h"

#include <QKeyEvent>
#include <QMouseEvent>

#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkDataArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStaticCellLocator.h>

#include <glm/geometric.hpp>

#include <array>

namespace tuft::modeler {

namespace {

// A press and release closer than this (in pixels) is a click, not a drag.
constexpr int kClickSlop = 3;

} // namespace

Ray HairView::ray(const QPoint& position) const {
  const double ratio = devicePixelRatioF();
  const int* size = const_cast<HairView*>(this)->renderWindow()->GetSize();
  const double x = position.x() * ratio;
  const double y = size[1] - position.y() * ratio - 1;
  std::array<Vec3, 2> ends;
  for (int i = 0; i < 2; ++i) {
    renderer_->SetDisplayPoint(x, y, i);
    renderer_->DisplayToWorld();
    const double* w = renderer_->GetWorldPoint();
    ends[i] = Vec3(w[0], w[1], w[2]) / (w[3] != 0 ? w[3] : 1.0);
  }
  Ray result;
  result.origin = ends[0];
  result.direction = glm::normalize(ends[1] - ends[0]);
  return result;
}

Vec3 HairView::towardsCamera() const {
  double direction[3];
  renderer_->GetActiveCamera()->GetDirectionOfProjection(direction);
  return -glm::normalize(Vec3(direction[0], direction[1], direction[2]));
}

std::optional<Vec3> HairView::pickHead(const QPoint& position) {
  if (headData_->GetNumberOfCells() == 0) return std::nullopt;
  const double ratio = devicePixelRatioF();
  const int* size = renderWindow()->GetSize();
  // Roots go on the head even while it is hidden.
  const vtkTypeBool visible = headActor_->GetVisibility();
  headActor_->VisibilityOn();
  const int hit =
      headPicker_->Pick(position.x() * ratio, size[1] - position.y() * ratio - 1, 0, renderer_);
  headActor_->SetVisibility(visible);
  if (!hit || headPicker_->GetCellId() < 0) return std::nullopt;
  const double* p = headPicker_->GetPickPosition();
  return Vec3(p[0], p[1], p[2]);
}

std::optional<std::int32_t> HairView::pickTuft(const QPoint& position) {
  if (hairData_->GetNumberOfCells() == 0) return std::nullopt;
  if (hairLocatorStale_) {
    hairLocator_->SetDataSet(hairData_);
    hairLocator_->Modified();
    hairLocator_->BuildLocator();
    hairLocatorStale_ = false;
  }
  const double ratio = devicePixelRatioF();
  const int* size = renderWindow()->GetSize();
  const int hit =
      tuftPicker_->Pick(position.x() * ratio, size[1] - position.y() * ratio - 1, 0, renderer_);
  if (!hit || tuftPicker_->GetActor() != hairActor_ || tuftPicker_->GetCellId() < 0)
    return std::nullopt;
  vtkDataArray* ids = hairData_->GetCellData()->GetArray(tuft::vtk::arrays::kTuftId);
  if (!ids) return std::nullopt;
  return static_cast<std::int32_t>(ids->GetTuple1(tuftPicker_->GetCellId()));
}

QPointF HairView::widgetPosition(const Vec3& world) const {
  renderer_->SetWorldPoint(world.x, world.y, world.z, 1.0);
  renderer_->WorldToDisplay();
  const double* d = renderer_->GetDisplayPoint();
  const double ratio = devicePixelRatioF();
  const int* size = const_cast<HairView*>(this)->renderWindow()->GetSize();
  return QPointF(d[0] / ratio, (size[1] - 1 - d[1]) / ratio);
}

bool HairView::event(QEvent* event) {
  switch (event->type()) {
  case QEvent::MouseButtonPress: {
    auto* mouse = static_cast<QMouseEvent*>(event);
    setFocus(Qt::MouseFocusReason);
    if (mouse->button() == Qt::LeftButton) {
      leftDown_ = true;
      moved_ = false;
      afterDoubleClick_ = false;
      pressPosition_ = mouse->pos();
      if (input_ && input_->pressed(mouse->pos(), mouse->modifiers())) {
        captured_ = true;
        return true;
      }
    }
    break;
  }
  case QEvent::MouseMove: {
    auto* mouse = static_cast<QMouseEvent*>(event);
    if (leftDown_ && (mouse->pos() - pressPosition_).manhattanLength() > kClickSlop) moved_ = true;
    if (captured_) {
      if (input_) input_->moved(mouse->pos(), true, mouse->buttons());
      return true;
    }
    if (input_) input_->moved(mouse->pos(), false, mouse->buttons());
    break;
  }
  case QEvent::MouseButtonRelease: {
    auto* mouse = static_cast<QMouseEvent*>(event);
    if (mouse->button() != Qt::LeftButton) break;
    const bool click = leftDown_ && !moved_ && !afterDoubleClick_;
    leftDown_ = false;
    if (captured_) {
      captured_ = false;
      if (input_) input_->released(mouse->pos());
      return true;
    }
    const bool handled = QVTKOpenGLNativeWidget::event(event);
    if (click && input_) input_->clicked(mouse->pos(), mouse->modifiers());
    return handled;
  }
  case QEvent::MouseButtonDblClick: {
    auto* mouse = static_cast<QMouseEvent*>(event);
    if (mouse->button() == Qt::LeftButton) {
      // Qt sends press, release, double click, release: the first click has been reported.
      afterDoubleClick_ = true;
      leftDown_ = true;
      moved_ = false;
      pressPosition_ = mouse->pos();
      if (input_) input_->doubleClicked(mouse->pos());
    }
    break;
  }
  case QEvent::KeyPress: {
    auto* key = static_cast<QKeyEvent*>(event);
    if (input_ && input_->keyPressed(key)) return true;
    break;
  }
  default:
    break;
  }
  return QVTKOpenGLNativeWidget::event(event);
}

} // namespace tuft::modeler
