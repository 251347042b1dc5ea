#pragma once
//! \file outside_warning.h
//! The draw tool's warning for a stroke that goes into the head (docs/modeler.md): the pieces
//! of the stroke whose centre line enters the head (tuft::strokeEntries) drawn over everything
//! in a warning colour along the control polygon, and the words for the status bar.

#include "tuft/inside.h"
#include "tuft/types.h"

#include <QString>

#include <vtkSmartPointer.h>

#include <optional>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace tuft::modeler {

class HairView;

//! The warning's overlay in a view.
class OutsideWarning {
public:
  //! The colour of a piece of stroke that enters the head (RGB in [0, 1]).
  static constexpr double kColor[3] = {1.0, 0.1, 0.35};

  //! Adds its overlay to the view's window (over the handles and the stroke being drawn).
  explicit OutsideWarning(HairView* view);
  ~OutsideWarning();
  OutsideWarning(const OutsideWarning&) = delete;
  OutsideWarning& operator=(const OutsideWarning&) = delete;

  //! Marks the pieces `entries` of the control polygon `points`; none hides the warning.
  void show(const std::vector<tuft::Vec3>& points, const std::vector<tuft::StrokeEntry>& entries);
  void hide();
  //! The pieces marked now.
  const std::vector<tuft::StrokeEntry>& entries() const { return entries_; }
  //! The line width of the marks, in pixels.
  static constexpr double kLineWidth = 5.0;

  //! The status bar's words for `entries` (empty for none): where the stroke enters the head,
  //! how deep, and whether keeping outside (`keepOutside`, the margin) lifts its hair out.
  static QString message(const std::vector<tuft::StrokeEntry>& entries,
                         const std::optional<double>& keepOutside);

private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor> actor_;
  std::vector<tuft::StrokeEntry> entries_;
};

} // namespace tuft::modeler
