#pragma once
//! \file swing.h
//! The modeler's Swing preview (docs/modeler.md, "Swing"): the hair as its spring bones move
//! it (tuft/spring.h, the VRMC_springBone algorithm an engine runs on the exported .glb) while
//! the head rocks (tuft::HeadRock), stepped at a fixed time step on a timer. It shows a posed
//! copy of the hair and moves the head's actor; the document is never changed, so turning it
//! off shows the rest mesh exactly as it was. A project without rig settings gets a rig with
//! the defaults for the preview (tuft::buildSpringRig), which is not saved.

#include "tuft/mesh.h"
#include "tuft/project.h"
#include "tuft/rig.h"
#include "tuft/spring.h"

#include <QElapsedTimer>
#include <QObject>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

class QTimer;

namespace tuft::modeler {

class Document;
class HairView;

//! Where the time of the last frame went, in milliseconds.
struct SwingTiming {
  double simulate = 0; //!< the spring-bone steps
  double pose = 0;     //!< joint transforms and skinning (poseMesh)
  double upload = 0;   //!< the posed positions and normals into the view's polydata
  double render = 0;   //!< drawing the frame (when the timer drew it)
};

//! The preview: a rig of the document's project, its simulation, and the posed hair.
class SwingPreview : public QObject {
  Q_OBJECT
public:
  //! The fixed time step (seconds): the one `tuft swing` and the three-vrm comparison use
  //! (docs/rig.md).
  static constexpr double kTimeStep = 1.0 / 60.0;
  //! At most this many steps per timer tick (a quarter of a second): the steps cost little
  //! beside the frame (docs/performance.md), so the motion keeps its real speed at a few
  //! frames a second; a longer stall (a dialog, a slow rebuild) is skipped, not caught up.
  static constexpr int kMaxStepsPerTick = 15;

  SwingPreview(Document* document, HairView* view, QObject* parent = nullptr);
  ~SwingPreview() override;

  //! Whether the preview runs (shows the posed hair).
  bool running() const { return simulation_ != nullptr; }
  //! Builds the rig of the document's project (rig.h, spring.h; the defaults where the project
  //! sets none) with the head at rest at t = 0, shows it and starts the timer. Throws
  //! tuft::Error when the rig cannot be made; nothing is shown then.
  void start();
  //! Stops the timer and shows the document's hair and head at rest again.
  void stop();

  //! The head's rock: amplitude (degrees) and period (seconds, > 0); its axis is the vertical
  //! through the rig's `head` joint H (docs/rig.md). Takes effect from the next step on.
  void setRock(double amplitudeDegrees, double period);
  const HeadRock& rock() const { return rock_; }

  //! Whether the timer advances the preview (on by default). The tests and the benchmark
  //! switch it off and call advance themselves.
  void setTimerEnabled(bool enabled);
  //! Advances by `steps` fixed time steps and puts the posed hair into the view's polydata
  //! (no render).
  void advance(int steps);

  //! The document changed while the preview runs: when only spring parameters changed
  //! (settings.spring and the tufts' and fills' spring overrides), they take effect at once and
  //! the motion goes on; otherwise the rig is built again and starts from rest at the head's
  //! current pose.
  void documentChanged();

  //! Seconds simulated since start.
  double time() const { return time_; }
  //! Steps simulated since start.
  long long steps() const { return steps_; }
  //! The head's pose now.
  glm::dmat4 headPose() const;
  //! The simulation (null when not running).
  const SpringSimulation* simulation() const { return simulation_.get(); }
  //! The posed hair (the document's mesh, its positions and normals moved).
  const HairMesh& posedMesh() const { return posed_; }
  //! The posed hair as shown.
  vtkPolyData* posedPolyData() const { return posedData_; }
  const SwingTiming& lastTiming() const { return timing_; }

signals:
  //! The preview started or stopped.
  void runningChanged(bool running);

private:
  //! The rig of the current project, its chains in the order of the document's mesh tufts.
  SpringRig buildRig(std::vector<TuftRig>* tuftRigs) const;
  void rebuild();
  void tick();
  void show();

  Document* document_;
  HairView* view_;
  QTimer* timer_;
  bool timerEnabled_ = true;
  QElapsedTimer clock_;
  double pending_ = 0; //!< wall-clock seconds not yet simulated
  HeadRock rock_;
  double time_ = 0;
  long long steps_ = 0;
  Project project_; //!< the project the rig was built from
  std::unique_ptr<SpringSimulation> simulation_;
  std::vector<VertexWeights> weights_;
  HairMesh posed_;
  vtkSmartPointer<vtkPolyData> posedData_;
  SwingTiming timing_;
};

} // namespace tuft::modeler
