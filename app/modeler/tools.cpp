#include "tools.h"

#include "document.h"
#include "outside_warning.h"

#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/groups.h"
#include "tuft/inside.h"
#include "tuft/keep_outside.h"
#include "tuft/sweep.h"
#include "tuft/symmetry.h"

#include <QKeyEvent>
#include <QRubberBand>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace tuft::modeler {

namespace {

// How close (in pixels) a press must be to a handle to grab it.
constexpr double kHandleGrabRadius = 10.0;

// A box smaller than this (in pixels, width and height) is a click.
constexpr int kBoxSlop = 3;

// Points closer than this fraction of the head size to the previous one are dropped: the
// stroke needs distinct consecutive points.
constexpr double kMinPointSpacing = 1e-4;

double headSize(const Document& document) {
  const Bounds b = headBounds(document.head().mesh);
  if (b.empty()) return 1.0;
  return glm::length(b.max - b.min);
}

// Where the stroke through `points` enters the head (none for a stroke the curve refuses).
std::vector<StrokeEntry> entries(const Document& document, const std::vector<Vec3>& points) {
  const HeadData& head = document.head();
  if (points.size() < 2 || !head.surface) return {};
  try {
    // A root on a tessellated head lies within about 1e-6 of it: not an entry.
    return strokeEntries(points, *head.surface, document.project().settings.f,
                         1e-6 * headSize(document));
  } catch (const tuft::Error&) {
    return {};
  }
}

} // namespace

ToolController::ToolController(Document* document, HairView* view, QObject* parent)
    : QObject(parent), document_(document), view_(view),
      outside_(std::make_unique<OutsideWarning>(view)) {
  view_->setInput(this);
}

ToolController::~ToolController() = default;

void ToolController::setTool(Tool tool) {
  if (tool == tool_) return;
  if (tool_ == Tool::Draw) cancelDrawing();
  tool_ = tool;
  emit toolChanged(tool_);
  if (tool_ == Tool::Draw)
    drawHint();
  else
    emit status({}); // the window says what the select tool expects
}

void ToolController::setDefaults(int d, int p, const Color& color) {
  defaultD_ = d;
  defaultP_ = p;
  defaultColor_ = color;
  if (!draft_.empty()) updateDraft(std::nullopt);
}

const Tuft* ToolController::selectedUserTuft() const {
  if (selection_.kind != Selection::Kind::Tuft) return nullptr;
  return document_->project().findTuft(selection_.id);
}

void ToolController::select(const Selection& selection) {
  Selection next = selection;
  if (next.kind == Selection::Kind::Tuft && !document_->findTuft(next.id)) next = {};
  if (next.kind == Selection::Kind::Fill && !document_->project().findFill(next.id)) next = {};
  std::vector<std::int32_t> tufts;
  if (next.kind == Selection::Kind::Tuft && document_->project().findTuft(next.id))
    tufts.push_back(next.id);
  setSelection(next, std::move(tufts));
}

void ToolController::setSelection(const Selection& next, std::vector<std::int32_t> tufts) {
  const bool changed = next != selection_ || tufts != tufts_;
  selection_ = next;
  tufts_ = std::move(tufts);
  showSelection();
  view_->scheduleRender();
  if (changed) emit selectionChanged();
}

void ToolController::selectTufts(const std::vector<std::int32_t>& ids, std::int32_t primary) {
  std::vector<std::int32_t> tufts;
  for (const std::int32_t id : ids)
    if (document_->project().findTuft(id) &&
        std::find(tufts.begin(), tufts.end(), id) == tufts.end())
      tufts.push_back(id);
  if (std::find(tufts.begin(), tufts.end(), primary) == tufts.end())
    primary = tufts.empty() ? 0 : tufts.front();
  const Selection next = tufts.empty() ? Selection{} : Selection{Selection::Kind::Tuft, primary};
  setSelection(next, std::move(tufts));
}

void ToolController::toggleTuft(std::int32_t id) {
  if (!document_->project().findTuft(id)) return;
  std::vector<std::int32_t> tufts = tufts_;
  const auto at = std::find(tufts.begin(), tufts.end(), id);
  if (at != tufts.end()) {
    tufts.erase(at);
    // The one added before becomes the primary one.
    selectTufts(tufts, tufts.empty() ? 0 : tufts.back());
  } else {
    tufts.push_back(id);
    selectTufts(tufts, id);
  }
}

std::vector<std::int32_t> ToolController::tuftsInRect(const QRect& rect) const {
  std::vector<std::int32_t> inside;
  const Project& project = document_->project();
  const HeadSurface* head = document_->head().surface.get();
  // Points behind the head (the roots of the back tufts seen from the front) do not count:
  // what the box takes is what the user sees in it.
  const double tolerance = 1e-3 * headSize(*document_);
  auto visible = [&](const Vec3& point, const QPoint& at) {
    if (!head) return true;
    const Vec3 eye = view_->ray(at).origin;
    const auto hit = head->firstHit(eye, point - eye);
    return !hit || glm::length(hit->point - eye) >= glm::length(point - eye) - tolerance;
  };
  for (const Tuft& tuft : project.tufts) {
    if (isTuftHidden(project, tuft.id) || isTuftLocked(project, tuft.id)) continue;
    for (const Vec3& point : tuft.points) {
      const QPointF shown = view_->widgetPosition(point);
      const QPoint at(static_cast<int>(std::lround(shown.x())),
                      static_cast<int>(std::lround(shown.y())));
      if (rect.contains(at) && visible(point, at)) {
        inside.push_back(tuft.id);
        break;
      }
    }
  }
  return inside;
}

void ToolController::keepExistingTufts() {
  std::vector<std::int32_t> kept;
  for (const std::int32_t id : tufts_)
    if (document_->project().findTuft(id)) kept.push_back(id);
  tufts_ = std::move(kept);
  if (selection_.kind == Selection::Kind::Tuft && document_->project().findTuft(selection_.id) &&
      std::find(tufts_.begin(), tufts_.end(), selection_.id) == tufts_.end())
    tufts_.insert(tufts_.begin(), selection_.id);
}

void ToolController::refresh() {
  // The selection may be gone (undo of its creation, a deleted tuft). No render here: the
  // window renders once after every change.
  Selection next = selection_;
  if (next.kind == Selection::Kind::Tuft && !document_->findTuft(next.id)) next = {};
  if (next.kind == Selection::Kind::Fill && !document_->project().findFill(next.id)) next = {};
  const std::vector<std::int32_t> before = tufts_;
  if (next.kind == Selection::Kind::Fill) {
    tufts_.clear();
  } else {
    keepExistingTufts();
    // A primary tuft that is gone: the next selected one takes its place.
    if (next.kind == Selection::Kind::None && !tufts_.empty())
      next = {Selection::Kind::Tuft, tufts_.back()};
  }
  const bool changed = next != selection_ || tufts_ != before;
  selection_ = next;
  showSelection();
  if (changed) emit selectionChanged();
}

void ToolController::showSelection() {
  std::vector<const HairMesh*> highlight;
  std::vector<Vec3> handles;
  const Project& project = document_->project();
  if (tufts_.size() > 1) {
    // Several tufts: each highlighted (hidden ones aside), no handles.
    for (const std::int32_t id : tufts_)
      if (!isTuftHidden(project, id)) highlight.push_back(document_->tuftMesh(id));
  } else if (selection_.kind == Selection::Kind::Tuft) {
    if (!isTuftHidden(project, selection_.id))
      highlight.push_back(document_->tuftMesh(selection_.id));
    // A locked tuft shows no handles: they cannot be dragged.
    if (const Tuft* tuft = selectedUserTuft(); tuft && !isTuftLocked(project, tuft->id))
      handles = tuft->points;
  } else if (selection_.kind == Selection::Kind::Fill) {
    if (const Fill* fill = document_->project().findFill(selection_.id)) {
      highlight.push_back(document_->tuftMesh(fill->start));
      if (fill->end != fill->start) highlight.push_back(document_->tuftMesh(fill->end));
    }
  }
  view_->setHighlight(highlight);
  view_->setHandles(handles, dragIndex_);
  // The selected tuft's stroke as drawn (a generated one's as generated), unless a tuft is
  // being drawn: then its marks are the draft's.
  selectionWarning_.clear();
  if (!draft_.empty()) return;
  const Tuft* selected =
      selection_.kind == Selection::Kind::Tuft ? document_->findTuft(selection_.id) : nullptr;
  if (const Tuft* user = selectedUserTuft()) selected = user;
  if (!selected) {
    outside_->hide();
    return;
  }
  const std::vector<StrokeEntry> found = entries(*document_, selected->points);
  outside_->show(selected->points, found);
  selectionWarning_ = OutsideWarning::message(found, selected->keepOutside);
}

void ToolController::drawHint() {
  // A stroke that enters the head says so first: that is what needs the user's attention.
  const QString warning = draftWarning_.isEmpty() ? QString() : draftWarning_ + ". ";
  if (draft_.empty()) {
    emit status(tr("Draw: click on the head to place the root of a new tuft"));
  } else if (draft_.size() == 1) {
    emit status(warning + tr("Draw: click on the plane to add the next point (X, Y, Z or C "
                             "turns the plane; Backspace removes the root, Esc cancels)"));
  } else {
    emit status(warning + tr("Draw: %1 points. Click to add more; Enter or double-click "
                             "finishes, Backspace removes the last point, Esc cancels")
                              .arg(draft_.size()));
  }
}

std::optional<Vec3> ToolController::planePoint(const QPoint& position) const {
  if (draft_.empty()) return std::nullopt;
  return intersectPlane(view_->ray(position), draft_.front(), view_->planeNormal());
}

void ToolController::updateDraft(const std::optional<Vec3>& hover) {
  std::vector<Vec3> points = draft_;
  const double spacing = kMinPointSpacing * headSize(*document_);
  if (hover && !points.empty() && glm::length(*hover - points.back()) > spacing)
    points.push_back(*hover);
  // The pieces that enter the head, marked while the mouse moves; the status bar says so
  // when that changes.
  const std::vector<StrokeEntry> found = entries(*document_, points);
  if (draft_.empty())
    outside_->hide();
  else
    outside_->show(points, found);
  const QString warning = OutsideWarning::message(found, kDefaultOutsideMargin);
  if (warning != draftWarning_) {
    draftWarning_ = warning;
    if (!draft_.empty()) drawHint();
  }
  if (points.size() < 2) {
    preview_.clear();
    previewError_.clear();
    view_->setDraft(draft_, nullptr);
    view_->scheduleRender();
    return;
  }
  Tuft tuft;
  tuft.points = points;
  tuft.d = defaultD_;
  tuft.p = defaultP_;
  tuft.color = defaultColor_;
  tuft.keepOutside = kDefaultOutsideMargin; // as finishDrawing makes it
  const ProjectSettings& settings = document_->project().settings;
  HairMesh preview;
  QString failure;
  try {
    if (const HeadSurface* surface = document_->head().surface.get())
      tuft.points =
          keepOutside(tuft.points, *surface, settings.f, keepOutsideOptions(tuft, settings));
    sweepTuft(tuftGeometry(tuft, settings), document_->head().mesh.center, settings.f,
              settings.sweep, preview);
    if (previewCheck_) previewCheck_(preview);
    view_->setDraft(draft_, &preview); // converting the mesh checks it too
  } catch (const std::exception& e) {
    // A point on top of H, a degenerate stroke, a mesh the view refuses: the mouse moves on
    // and the modeler with it, showing the last preview that could be made.
    failure = QString::fromStdString(e.what());
  }
  if (failure.isEmpty()) {
    preview_ = std::move(preview);
    previewError_.clear();
  } else {
    const bool said = failure == previewError_;
    previewError_ = failure;
    try {
      view_->setDraft(draft_, &preview_);
    } catch (const std::exception&) {
      preview_.clear();
      view_->setDraft(draft_, nullptr);
    }
    if (!said) emit status(tr("No preview here: %1").arg(failure));
  }
  view_->scheduleRender();
}

void ToolController::finishDrawing() {
  if (draft_.empty()) return;
  if (draft_.size() < 2) {
    emit status(tr("A tuft needs at least 2 points: click on the plane to add one"));
    return;
  }
  Tuft tuft;
  tuft.points = draft_;
  tuft.d = defaultD_;
  tuft.p = defaultP_;
  tuft.color = defaultColor_;
  // New tufts are kept outside the head (docs/modeler.md); the stroke stays as drawn.
  tuft.keepOutside = kDefaultOutsideMargin;
  EditResult added;
  try {
    added = addTuft(document_->project(), tuft);
    // With symmetry on, its twin is made in the same step (the drawn tuft stays selected).
    if (symmetry_)
      added.project = addTwin(added.project, added.id, *document_->head().surface).project;
    document_->change(tr("Draw tuft"), added.project);
  } catch (const tuft::Error& e) {
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  draft_.clear();
  draftWarning_.clear();
  view_->hidePlane();
  view_->setDraft({}, nullptr);
  preview_.clear();
  previewError_.clear();
  select({Selection::Kind::Tuft, added.id});
  const QString made = tr("Tuft %1 made with %2 points").arg(added.id).arg(tuft.points.size());
  emit status(selectionWarning_.isEmpty() ? made + tr(". Click on the head for the next root")
                                          : made + ". " + selectionWarning_);
}

void ToolController::removeLastPoint() {
  if (draft_.empty()) return;
  draft_.pop_back();
  if (draft_.empty()) view_->hidePlane();
  updateDraft(std::nullopt);
  drawHint();
}

void ToolController::cancelDrawing() {
  const bool had = !draft_.empty();
  draft_.clear();
  draftWarning_.clear();
  showSelection();
  view_->hidePlane();
  view_->setDraft({}, nullptr);
  preview_.clear();
  previewError_.clear();
  view_->scheduleRender();
  if (had) emit status(tr("Drawing cancelled"));
}

void ToolController::snapPlane(PlaneSnap snap) {
  switch (snap) {
  case PlaneSnap::Camera:
    view_->setPlaneNormal(view_->towardsCamera());
    break;
  case PlaneSnap::X:
    view_->setPlaneNormal({1, 0, 0});
    break;
  case PlaneSnap::Y:
    view_->setPlaneNormal({0, 1, 0});
    break;
  case PlaneSnap::Z:
    view_->setPlaneNormal({0, 0, 1});
    break;
  }
  view_->scheduleRender();
}

bool ToolController::pressed(const QPoint& position, Qt::KeyboardModifiers modifiers) {
  if (tool_ != Tool::Select) return false;
  // Ctrl+drag: a box selection (Ctrl+Shift+drag adds to the selection); a Ctrl-click ends as
  // a toggle (finishBox).
  if (modifiers & Qt::ControlModifier) {
    boxStart_ = position;
    boxAdds_ = (modifiers & Qt::ShiftModifier) != 0;
    if (!rubberBand_) rubberBand_ = new QRubberBand(QRubberBand::Rectangle, view_);
    rubberBand_->setGeometry(QRect(position, QSize()));
    rubberBand_->show();
    return true;
  }
  if (!view_->handlesVisible() || tufts_.size() > 1) return false;
  const Tuft* tuft = selectedUserTuft();
  if (!tuft || isTuftLocked(document_->project(), tuft->id)) return false;
  // With symmetry on, a drag moves the twin too: not one in a locked group.
  const std::int32_t twin = symmetry_ ? twinOf(document_->project(), tuft->id) : 0;
  const bool twinLocked = twin && isTuftLocked(document_->project(), twin);
  // The nearest handle within reach on the screen.
  int best = -1;
  double bestDistance = kHandleGrabRadius;
  for (std::size_t i = 0; i < tuft->points.size(); ++i) {
    const QPointF at = view_->widgetPosition(tuft->points[i]);
    const double distance = std::hypot(at.x() - position.x(), at.y() - position.y());
    if (distance <= bestDistance) {
      bestDistance = distance;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return false;
  if (twinLocked) {
    emit status(tr("Tuft %1, the twin of tuft %2, is in the locked group %3: unlock the group "
                   "or turn Symmetry off")
                    .arg(twin)
                    .arg(tuft->id)
                    .arg(QString::fromStdString(groupLabel(*groupOf(document_->project(), twin)))));
    return true; // the press is taken: no camera turn under a refused drag
  }
  dragIndex_ = best;
  dragBefore_ = document_->project();
  dragPlaneOrigin_ = tuft->points[best];
  dragPlaneNormal_ = view_->towardsCamera();
  dragMoved_ = false;
  showSelection();
  view_->scheduleRender();
  emit status(best == 0 ? tr("Moving the root over the head")
                        : tr("Moving point %1 on a plane facing the camera").arg(best + 1));
  return true;
}

void ToolController::moved(const QPoint& position, bool captured, Qt::MouseButtons buttons) {
  if (captured && boxStart_) {
    rubberBand_->setGeometry(QRect(*boxStart_, position).normalized());
    return;
  }
  if (captured && dragIndex_ >= 0) {
    std::optional<Vec3> target;
    // The root stays on the head; other points move in a plane facing the camera.
    if (dragIndex_ == 0)
      target = view_->pickHead(position);
    else
      target = intersectPlane(view_->ray(position), dragPlaneOrigin_, dragPlaneNormal_);
    if (!target) return;
    try {
      // The window shows the change (and the handles through refresh) and renders.
      const HeadSurface& head = *document_->head().surface;
      Project moved = moveControlPoint(document_->project(), selection_.id,
                                       static_cast<std::size_t>(dragIndex_), *target, head);
      if (symmetry_) moved = propagateToTwin(moved, selection_.id, head); // its twin follows
      document_->setProject(moved);
      dragMoved_ = true;
    } catch (const tuft::Error&) {
      // A position the stroke cannot take (on top of a neighbour): wait for the next one.
    }
    return;
  }
  if (tool_ == Tool::Draw && !draft_.empty() && buttons == Qt::NoButton)
    updateDraft(planePoint(position));
}

void ToolController::finishBox(const QPoint& position) {
  const QRect box = QRect(*boxStart_, position).normalized();
  boxStart_.reset();
  rubberBand_->hide();
  if (box.width() < kBoxSlop && box.height() < kBoxSlop) {
    clicked(position, Qt::ControlModifier);
    return;
  }
  std::vector<std::int32_t> ids = boxAdds_ ? tufts_ : std::vector<std::int32_t>{};
  const std::vector<std::int32_t> inside = tuftsInRect(box);
  ids.insert(ids.end(), inside.begin(), inside.end());
  selectTufts(ids, inside.empty() ? selection_.id : inside.front());
  emit status(inside.empty()
                  ? tr("No tuft in the box")
                  : tr("%1 tuft(s) in the box, %2 selected").arg(inside.size()).arg(tufts_.size()));
}

void ToolController::released(const QPoint& position) {
  if (boxStart_) {
    finishBox(position);
    return;
  }
  if (dragIndex_ < 0) return;
  const int index = dragIndex_;
  dragIndex_ = -1;
  if (dragMoved_) {
    try {
      document_->change(index == 0 ? tr("Move root") : tr("Move control point"), dragBefore_,
                        document_->project());
    } catch (const tuft::Error& e) {
      emit failed(QString::fromStdString(e.what()));
    }
  }
  showSelection();
  view_->scheduleRender();
  emit status({}); // the window says what the select tool expects
}

void ToolController::clicked(const QPoint& position, Qt::KeyboardModifiers modifiers) {
  if (tool_ == Tool::Select) {
    const std::optional<std::int32_t> id = view_->pickTuft(position);
    const Project& project = document_->project();
    if (id && isTuftLocked(project, *id)) {
      const TuftGroup* group = groupOf(project, *id);
      emit status(tr("Tuft %1 is in the locked group %2: unlock the group to edit it")
                      .arg(*id)
                      .arg(QString::fromStdString(group ? groupLabel(*group) : std::string())));
      return;
    }
    if (id && (modifiers & (Qt::ControlModifier | Qt::ShiftModifier))) {
      if (!project.findTuft(*id)) {
        emit status(tr("Tuft %1 is generated by fill %2: only drawn tufts are selected together")
                        .arg(*id)
                        .arg(document_->generatingFill(*id).value_or(0)));
        return;
      }
      const bool was = std::find(tufts_.begin(), tufts_.end(), *id) != tufts_.end();
      toggleTuft(*id);
      emit status((was ? tr("Tuft %1 taken out of the selection, %2 selected")
                       : tr("Tuft %1 added to the selection, %2 selected"))
                      .arg(*id)
                      .arg(tufts_.size()));
      return;
    }
    if (id) {
      select({Selection::Kind::Tuft, *id});
      const QString warning = selectionWarning_.isEmpty() ? QString() : ". " + selectionWarning_;
      if (const auto fill = document_->generatingFill(*id))
        emit status(tr("Tuft %1, generated by fill %2").arg(*id).arg(*fill) + warning);
      else
        emit status(tr("Tuft %1 selected").arg(*id) + warning);
    } else if (modifiers & (Qt::ControlModifier | Qt::ShiftModifier)) {
      emit status(tr("Nothing there to add to the selection"));
    } else {
      select({});
      emit status(tr("Nothing there to select"));
    }
    return;
  }

  if (draft_.empty()) {
    const std::optional<Vec3> root = view_->pickHead(position);
    if (!root) {
      emit status(tr("Missed the head: the root of a tuft must be on the head"));
      return;
    }
    draft_.push_back(*root);
    view_->showPlane(*root, view_->towardsCamera(), 0.9 * headSize(*document_));
    updateDraft(std::nullopt);
    drawHint();
    return;
  }

  const std::optional<Vec3> point = planePoint(position);
  if (!point) {
    emit status(tr("The view ray does not meet the plane: turn the plane or the camera"));
    return;
  }
  if (glm::length(*point - draft_.back()) <= kMinPointSpacing * headSize(*document_)) return;
  draft_.push_back(*point);
  updateDraft(std::nullopt);
  drawHint();
}

void ToolController::doubleClicked(const QPoint&) {
  if (tool_ == Tool::Draw && draft_.size() >= 2) finishDrawing();
}

bool ToolController::keyPressed(QKeyEvent* event) {
  if (tool_ == Tool::Draw) {
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
      finishDrawing();
      return true;
    case Qt::Key_Backspace:
      removeLastPoint();
      return true;
    case Qt::Key_Escape:
      if (draft_.empty()) {
        setTool(Tool::Select);
      } else {
        cancelDrawing();
        drawHint();
      }
      return true;
    case Qt::Key_X:
      snapPlane(PlaneSnap::X);
      return true;
    case Qt::Key_Y:
      snapPlane(PlaneSnap::Y);
      return true;
    case Qt::Key_Z:
      if (event->modifiers() & Qt::ControlModifier) return false; // undo
      snapPlane(PlaneSnap::Z);
      return true;
    case Qt::Key_C:
      snapPlane(PlaneSnap::Camera);
      return true;
    default:
      return false;
    }
  }
  if (event->key() == Qt::Key_Escape) {
    select({});
    return true;
  }
  return false;
}

} // namespace tuft::modeler
