#pragma once
//! \file tools.h
//! What the mouse and keys do in the 3D view: the select tool (pick a tuft, drag its control
//! points) and the draw tool (paper 3.1: the root on the head, then points on a projection
//! plane through it). Edits go to the document as undoable changes.

#include "hairview.h"

#include "tuft/mesh.h"
#include "tuft/project.h"
#include "tuft/projection_plane.h"
#include "tuft/types.h"

#include <QObject>
#include <QRect>
#include <QString>

#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QRubberBand;

namespace tuft::modeler {

class Document;
class OutsideWarning;

//! The tools of the 3D view.
enum class Tool {
  Select, //!< click a tuft to select it, drag its handles
  Draw    //!< click the head for a root, then points on the plane
};

//! What is selected.
struct Selection {
  enum class Kind { None, Tuft, Fill };
  Kind kind = Kind::None; //!< what kind of thing
  std::int32_t id = 0;    //!< its id (tufts: user or generated)
  bool operator==(const Selection& o) const { return kind == o.kind && id == o.id; }
  bool operator!=(const Selection& o) const { return !(*this == o); }
};

//! The axis the projection plane's normal can be snapped to.
enum class PlaneSnap { Camera, X, Y, Z };

//! The tools, the selection and the tuft being drawn.
class ToolController : public QObject, public ViewInput {
  Q_OBJECT
public:
  ToolController(Document* document, HairView* view, QObject* parent = nullptr);
  ~ToolController() override;

  Tool tool() const { return tool_; }
  //! Switches tools; leaving the draw tool cancels the tuft being drawn.
  void setTool(Tool tool);

  //! The primary selection: the tuft or fill the panels show (of several selected tufts, the
  //! one clicked last).
  const Selection& selection() const { return selection_; }
  //! Selects (and highlights) a tuft or fill alone; an unknown id selects nothing.
  void select(const Selection& selection);

  //! The user tufts selected, in the order they were added (the primary one among them);
  //! empty when the selection is a fill, a generated tuft or nothing. Ctrl- or Shift-click and
  //! box selection (Ctrl+drag) select several.
  const std::vector<std::int32_t>& selectedTufts() const { return tufts_; }
  //! Selects the user tufts `ids` (ids that are no user tuft dropped), `primary` the one the
  //! panels show (the first when it is not among them); an empty list selects nothing.
  void selectTufts(const std::vector<std::int32_t>& ids, std::int32_t primary = 0);
  //! Adds the user tuft `id` to the selection (it becomes the primary one), or takes it out
  //! when it is in it (Ctrl- or Shift-click).
  void toggleTuft(std::int32_t id);
  //! The user tufts that are neither hidden nor locked (tuft/groups.h) with a control point
  //! inside `rect` (widget coordinates) on the screen and not behind the head, in project order.
  std::vector<std::int32_t> tuftsInRect(const QRect& rect) const;

  //! New tufts get these.
  void setDefaults(int d, int p, const tuft::Color& color);
  int defaultD() const { return defaultD_; }
  int defaultP() const { return defaultP_; }
  const tuft::Color& defaultColor() const { return defaultColor_; }

  //! Live symmetry (tuft/symmetry.h, docs/modeler.md): a tuft drawn gets its mirror twin, and a
  //! control point moved moves in the twin too, in the same undo step.
  void setSymmetry(bool on) { symmetry_ = on; }
  bool symmetry() const { return symmetry_; }

  //! The points of the tuft being drawn (root first); empty when none is.
  const std::vector<tuft::Vec3>& draftPoints() const { return draft_; }
  //! Ends the tuft being drawn: with 2 points or more it becomes a tuft (selected).
  void finishDrawing();
  //! Removes the last point of the tuft being drawn (the root last: then nothing is drawn).
  void removeLastPoint();
  //! Drops the tuft being drawn.
  void cancelDrawing();
  //! Turns the projection plane: facing the camera, or its normal along an axis.
  void snapPlane(PlaneSnap snap);

  //! Shows the selection again after the document changed (the ids may be gone).
  void refresh();

  //! The hair shown for the tuft being drawn: the last preview that could be made (empty when
  //! none has been, or with fewer than 2 points).
  const tuft::HairMesh& draftPreview() const { return preview_; }
  //! Why the last preview could not be made (it is also said in the status bar); empty when it
  //! was made.
  const QString& previewError() const { return previewError_; }
  //! A check run on every preview before it is shown; what it throws is handled as a preview
  //! that failed (the tests' way to make one fail). None by default.
  void setPreviewCheck(std::function<void(const tuft::HairMesh&)> check) {
    previewCheck_ = std::move(check);
  }

  //! The marks of a stroke that enters the head (outside_warning.h): of the tuft being drawn
  //! while there is one, else of the selected tuft.
  const OutsideWarning& outsideWarning() const { return *outside_; }
  //! The status bar's words about the selected tuft's stroke entering the head; empty when it
  //! does not.
  QString selectionWarning() const { return selectionWarning_; }

  // ViewInput
  bool pressed(const QPoint& position, Qt::KeyboardModifiers modifiers) override;
  void moved(const QPoint& position, bool captured, Qt::MouseButtons buttons) override;
  void released(const QPoint& position) override;
  void clicked(const QPoint& position, Qt::KeyboardModifiers modifiers) override;
  void doubleClicked(const QPoint& position) override;
  bool keyPressed(QKeyEvent* event) override;

signals:
  //! What the tool expects next, for the status bar; empty: nothing beyond the current state
  //! (the window's MainWindow::stateText).
  void status(const QString& message);
  void selectionChanged();
  void toolChanged(Tool tool);
  //! An edit was refused (shown in a message box by the window).
  void failed(const QString& message);

private:
  std::optional<tuft::Vec3> planePoint(const QPoint& position) const;
  void updateDraft(const std::optional<tuft::Vec3>& hover);
  void showSelection();
  void drawHint();
  const tuft::Tuft* selectedUserTuft() const;
  //! Makes `next` the primary selection and `tufts` the selected tufts, shows them, and says so
  //! when they changed.
  void setSelection(const Selection& next, std::vector<std::int32_t> tufts);
  //! Ends a box selection at `position`: a box smaller than a click toggles the tuft there.
  void finishBox(const QPoint& position);
  //! The tufts of the selection kept after a document change, the primary one first if kept.
  void keepExistingTufts();

  Document* document_;
  HairView* view_;
  Tool tool_ = Tool::Select;
  Selection selection_;
  std::vector<std::int32_t> tufts_; // see selectedTufts

  // A box being dragged (Ctrl+drag on the select tool): where it started, its rubber band.
  std::optional<QPoint> boxStart_;
  bool boxAdds_ = false; // Ctrl+Shift: the tufts in the box are added to the selection
  QRubberBand* rubberBand_ = nullptr;

  int defaultD_ = 50;
  bool symmetry_ = false; // see setSymmetry
  int defaultP_ = 50;
  tuft::Color defaultColor_;

  std::vector<tuft::Vec3> draft_;
  // The preview of the tuft being drawn, kept when the next one fails (updateDraft).
  tuft::HairMesh preview_;
  QString previewError_;
  std::function<void(const tuft::HairMesh&)> previewCheck_;
  // Where the stroke enters the head: its marks, and the words for the draft and the selection.
  std::unique_ptr<OutsideWarning> outside_;
  QString draftWarning_;
  QString selectionWarning_;

  // A control point being dragged.
  int dragIndex_ = -1;
  tuft::Project dragBefore_;
  tuft::Vec3 dragPlaneOrigin_{0.0};
  tuft::Vec3 dragPlaneNormal_{0.0};
  bool dragMoved_ = false;
};

//! Where a view ray meets the plane through `origin` with `normal` (tuft::rayOnPlane).
inline std::optional<tuft::Vec3> intersectPlane(const Ray& ray, const tuft::Vec3& origin,
                                                const tuft::Vec3& normal) {
  return tuft::rayOnPlane(ray.origin, ray.direction, origin, normal);
}

} // namespace tuft::modeler
