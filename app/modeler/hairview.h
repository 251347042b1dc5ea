#pragma once
//! \file hairview.h
//! The 3D view of the modeler: a QVTKOpenGLNativeWidget that shows the head and the hair
//! (one actor each; the hair with a coarse level of detail for camera moves),
//! the selection's outline, control-point handles, the tuft being drawn and
//! its projection plane (vtkImplicitPlaneWidget2); answers picking and ray queries; and
//! hands mouse and key input to the current tool before VTK's trackball camera gets it.

#include "hairview_lod.h"

#include "tuft/mesh.h"
#include "tuft/types.h"
#include "tuft/vtk/toon.h"

#include <QElapsedTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <glm/mat4x4.hpp>

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>
#include <vector>

class QKeyEvent;
class vtkCellPicker;
class vtkImplicitPlaneWidget2;
class vtkStaticCellLocator;

namespace tuft::modeler {

//! What the current tool does with the view's input. The view asks the tool first; what the
//! tool leaves goes to the trackball camera (left drag rotates, middle drag or shift+left
//! pans, right drag or the wheel zooms) and to the plane widget.
class ViewInput {
public:
  virtual ~ViewInput() = default;
  //! A left button press. Return true to take the whole drag (the camera does not move).
  virtual bool pressed(const QPoint& position, Qt::KeyboardModifiers modifiers) = 0;
  //! The mouse moved; `captured` during a drag the tool took, otherwise hovering or a
  //! camera drag (`buttons` says which).
  virtual void moved(const QPoint& position, bool captured, Qt::MouseButtons buttons) = 0;
  //! The end of a drag the tool took.
  virtual void released(const QPoint& position) = 0;
  //! A left click: press and release without moving in between.
  virtual void clicked(const QPoint& position, Qt::KeyboardModifiers modifiers) = 0;
  //! A left double click (the first click of it was reported by clicked).
  virtual void doubleClicked(const QPoint& position) = 0;
  //! A key press while the view has the focus. Return true when the tool used it.
  virtual bool keyPressed(QKeyEvent* event) = 0;
};

//! A ray in world coordinates.
struct Ray {
  tuft::Vec3 origin{0.0};    //!< on the near clipping plane
  tuft::Vec3 direction{0.0}; //!< unit, into the scene
};

//! `hair` (a hair vtkPolyData with its TuftId cell array) without the triangles of the tufts
//! `hidden` (sorted ids): its points and point arrays shared, its triangles and their cell
//! arrays copied. What HairView draws and picks while groups are hidden.
vtkSmartPointer<vtkPolyData> withoutTufts(vtkPolyData* hair,
                                          const std::vector<std::int32_t>& hidden);

//! The modeler's 3D view.
class HairView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
public:
  explicit HairView(QWidget* parent = nullptr);
  ~HairView() override;

  //! Who receives the input first (null: the camera gets everything).
  void setInput(ViewInput* input) { input_ = input; }

  //! The head to show and to pick roots on.
  void setHead(vtkPolyData* head);
  //! The hair polydata to show (the document's; kept, followed when it changes); call
  //! hairChanged after its content changes.
  void setHair(vtkPolyData* hair);
  //! The hair's content changed: picking rebuilds its locator on the next pick.
  void hairChanged();

  //! The Swing preview (swing.h): shows `posed` in place of the hair and the head moved by
  //! `headPose` (a rigid transform of the modelling frame); null `posed` shows the hair and the
  //! head at rest again. While posed, the selection's outline and the handles are hidden: they
  //! show the rest pose.
  void setPose(vtkPolyData* posed, const glm::dmat4& headPose);
  //! Whether the Swing preview's pose is shown.
  bool posed() const { return restHair_ != nullptr; }
  //! The head's transform as shown (the identity at rest).
  const glm::dmat4& headPose() const { return headPose_; }
  //! The hair shown: the one of setHair, or the posed copy of setPose, without the hidden
  //! tufts (setHiddenTufts).
  vtkPolyData* shownHair() const { return hairData_; }
  //! Tufts (user and generated ids, any order) left out of the hair drawn and picked: the
  //! tufts of hidden groups (tuft/groups.h). Empty shows every tuft, the hair as set.
  //! Returns whether the hidden tufts changed (the hair shown was then made anew).
  bool setHiddenTufts(std::vector<std::int32_t> ids);
  const std::vector<std::int32_t>& hiddenTufts() const { return hiddenTufts_; }

  //! Tufts outlined as selected (their swept meshes): a silhouette in the selection colour
  //! around them, their own colour left as it is; empty for none.
  void setHighlight(const std::vector<const tuft::HairMesh*>& tufts);
  //! Control-point handles (the first is the root, drawn red) joined by the control polygon;
  //! `active` (-1 for none) is drawn larger. Empty hides them.
  void setHandles(const std::vector<tuft::Vec3>& points, int active = -1);
  //! The tuft being drawn: its points so far and a preview of its sweep (may be null).
  void setDraft(const std::vector<tuft::Vec3>& points, const tuft::HairMesh* preview);

  //! Shows the projection plane through `origin` with `normal`, `size` across.
  void showPlane(const tuft::Vec3& origin, const tuft::Vec3& normal, double size);
  //! Hides the projection plane.
  void hidePlane();
  //! Whether the projection plane is shown (by the draw tool; see setPlaneVisible).
  bool planeShown() const { return planeShown_; }
  //! The plane's unit normal.
  tuft::Vec3 planeNormal() const;
  //! Turns the plane, keeping it through its origin.
  void setPlaneNormal(const tuft::Vec3& normal);
  //! The plane widget's representation (for tests that grab its arrow).
  vtkImplicitPlaneRepresentation* planeRepresentation() const { return planeRepresentation_; }

  //! View options.
  void setHeadVisible(bool visible);
  void setHandlesVisible(bool visible);
  void setPlaneVisible(bool visible);
  void setToon(bool toon);
  bool headVisible() const { return headVisible_; }
  bool handlesVisible() const { return handlesVisible_; }
  bool planeVisible() const { return planeVisible_; }
  bool toon() const { return toon_; }

  //! Whether the hair may be drawn at its coarse level of detail (hairview_lod.h) while the
  //! camera moves: a frame drawn at the render window's interactive rate (what
  //! vtkInteractorStyle sets from the interactor's DesiredUpdateRate for the length of a drag)
  //! draws the coarse hair when the last full frame took longer than 1 / that rate. On by
  //! default; off, every frame is the full mesh (the DesiredUpdateRate is then the
  //! StillUpdateRate).
  void setLevelOfDetail(bool on);
  bool levelOfDetail() const { return levelOfDetail_; }
  //! Whether the last frame drew the coarse hair (and the coarse head with it).
  bool lastFrameCoarse() const { return lastFrameCoarse_; }
  //! The interactor's DesiredUpdateRate (frames a second) with the level of detail on.
  static constexpr double kInteractiveUpdateRate = 15.0;
  //! The coarse hair's filter (its output and run count are for the tests).
  CoarseHairFilter* coarseHairFilter() const { return lodFilter_; }
  //! Triangles of the hair and of its coarse level of detail (as last made).
  vtkIdType hairTriangles() const { return hairData_->GetNumberOfCells(); }
  vtkIdType coarseHairTriangles() const;
  //! The coarse head's filter (hairview_lod.h), drawn with the coarse hair; its output and
  //! run count are for the tests.
  CoarseHeadFilter* coarseHeadFilter() const { return headLodFilter_; }
  //! Triangles of the head and of its coarse level of detail (as last made).
  vtkIdType headTriangles() const { return headData_->GetNumberOfCells(); }
  vtkIdType coarseHeadTriangles() const;
  //! The head as the last frame drew it: the head, or the coarse head during a camera move.
  vtkPolyData* shownHead() const;

  //! Frame times of a camera turn drawn as a camera drag draws it.
  struct OrbitTiming {
    std::vector<double> frameMs; //!< each frame, from the camera move to the frame finished
    int coarseFrames = 0;        //!< frames that drew the coarse hair
  };
  //! Turns the camera 2 degrees about the view up `frames` times, each frame rendered at the
  //! interactor's DesiredUpdateRate (what vtkInteractorStyle sets while a drag lasts) and
  //! waited for (glFinish), then turns it back and draws one still frame.
  OrbitTiming timeOrbit(int frames);

  //! One of tuft::vtk::renderViews(): "front", "back", "left", "right", "top",
  //! "three-quarter"; fits head and hair. Unknown names are ignored.
  void setStandardView(const std::string& view);
  //! The three-quarter view.
  void resetView();

  //! The view ray through a widget position.
  Ray ray(const QPoint& position) const;
  //! Unit vector from the focal point towards the camera.
  tuft::Vec3 towardsCamera() const;
  //! The head point under a widget position (vtkCellPicker on the head alone, through a
  //! vtkStaticCellLocator), or nullopt when the ray misses the head.
  std::optional<tuft::Vec3> pickHead(const QPoint& position);
  //! The id of the tuft under a widget position (the hair's TuftId cell array), or nullopt
  //! when the head or nothing is nearer.
  std::optional<std::int32_t> pickTuft(const QPoint& position);
  //! The widget position (device-independent pixels) where a world point is drawn.
  QPointF widgetPosition(const tuft::Vec3& world) const;

  //! The picture of the 3D view as last rendered (RGB), read with vtkWindowToImageFilter.
  vtkSmartPointer<vtkImageData> capture();
  //! Renders now.
  void render();
  //! Renders once control is back in the event loop; requests made before then are served
  //! by that one frame (an edit that changes the hair, the selection and the panels draws
  //! once).
  void scheduleRender();
  //! The renderer of the scene.
  vtkRenderer* renderer() const { return renderer_; }
  //! Milliseconds from `since` (a QElapsedTimer's msecsSinceReference) to the first frame,
  //! or -1 before it.
  qint64 firstFrameTime() const { return firstFrame_; }
  //! Sets the clock start for firstFrameTime (by default: when the view was made).
  void setStartTime(qint64 msecsSinceReference) { startTime_ = msecsSinceReference; }

signals:
  //! The user turned the projection plane (its new unit normal).
  void planeTurned(const tuft::Vec3& normal);
  //! The first frame was drawn.
  void firstFrame();

protected:
  bool event(QEvent* event) override;

private:
  void updateToonViewport();
  void updateVisibility();
  //! hairData_ made from fullHair_ and hiddenTufts_, and given to the mappers.
  void showHair();
  void applyHeadPose();
  void placePlane();
  void frameFinished();
  void frameStarting();

  ViewInput* input_ = nullptr;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkRenderer> overlay_;
  vtkSmartPointer<vtkActor> headActor_;
  vtkSmartPointer<vtkActor> hairActor_;
  vtkSmartPointer<vtkPolyDataMapper> hairMapper_;
  vtkSmartPointer<vtkPolyDataMapper> lodMapper_;
  double lastFullFrameSeconds_ = 0.0; //!< wall clock, the frame waited for
  QElapsedTimer frameClock_;          //!< since the start of the frame being drawn
  vtkSmartPointer<CoarseHairFilter> lodFilter_;
  vtkSmartPointer<vtkPolyDataMapper> headMapper_;
  vtkSmartPointer<vtkPolyDataMapper> headLodMapper_;
  vtkSmartPointer<CoarseHeadFilter> headLodFilter_;
  bool levelOfDetail_ = true;
  bool lastFrameCoarse_ = false;
  vtkSmartPointer<vtkActor> headOutline_;
  vtkSmartPointer<vtkActor> hairOutline_;
  vtkSmartPointer<vtkActor> coarseOutline_;
  vtkSmartPointer<vtkActor> highlightActor_;
  vtkSmartPointer<vtkActor> handleActor_;
  vtkSmartPointer<vtkActor> polygonActor_;
  vtkSmartPointer<vtkActor> draftPointsActor_;
  vtkSmartPointer<vtkActor> draftLineActor_;
  vtkSmartPointer<vtkActor> previewActor_;
  vtkSmartPointer<vtkPolyData> headData_;
  vtkSmartPointer<vtkPolyData> hairData_; //!< drawn and picked: fullHair_ less hiddenTufts_
  vtkSmartPointer<vtkPolyData> fullHair_; //!< as setHair gave it
  std::vector<std::int32_t> hiddenTufts_; //!< sorted (setHiddenTufts)
  vtkSmartPointer<vtkPolyData> restHair_; //!< the hair while a pose is shown (setPose)
  glm::dmat4 headPose_{1.0};
  vtkSmartPointer<vtkCellPicker> headPicker_;
  vtkSmartPointer<vtkCellPicker> tuftPicker_;
  vtkSmartPointer<vtkStaticCellLocator> headLocator_;
  vtkSmartPointer<vtkStaticCellLocator> hairLocator_;
  vtkSmartPointer<vtkImplicitPlaneWidget2> planeWidget_;
  vtkSmartPointer<vtkImplicitPlaneRepresentation> planeRepresentation_;
  tuft::Vec3 planeOrigin_{0.0};
  tuft::Vec3 planeNormal_{0, 0, 1};
  double planeSize_ = 1.0;
  bool planeShown_ = false;
  bool hairLocatorStale_ = true;
  bool headVisible_ = true;
  bool handlesVisible_ = true;
  bool planeVisible_ = true;
  bool toon_ = false;
  tuft::vtk::ToonOptions toonOptions_;
  tuft::vtk::ToonOptions selectionOutline_;
  double handleRadius_ = 0.1;

  // Click detection: a press and release with no movement in between.
  QPoint pressPosition_;
  bool leftDown_ = false;
  bool moved_ = false;
  bool captured_ = false;
  bool afterDoubleClick_ = false;

  bool renderScheduled_ = false;
  qint64 startTime_ = 0;
  qint64 firstFrame_ = -1;
};

} // namespace tuft::modeler
