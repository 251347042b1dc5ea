#pragma once
//! \file fillpreview.h
//! The span a fill will cover, shown in the 3D view while its ends and direction are chosen
//! in the fill panel: the arc over the scalp from the start tuft's root to the end tuft's
//! (in a warning colour, with the reason in words, when it runs over the face: eq. 8's face
//! side, tuft/fill_span.h) and ghost roots where the tufts it will make grow. Also the words
//! the fill panel uses for the generator's messages.

#include "tuft/fill_span.h"
#include "tuft/types.h"

#include <QCoreApplication>
#include <QString>

#include <vtkSmartPointer.h>

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace tuft::modeler {

//! The preview's actors in a renderer (the view's main one: the arc is hidden where the head
//! is in front of it, as the hair would be).
class FillPreview {
  Q_DECLARE_TR_FUNCTIONS(FillPreview)

public:
  explicit FillPreview(vtkRenderer* renderer);
  ~FillPreview();
  FillPreview(const FillPreview&) = delete;
  FillPreview& operator=(const FillPreview&) = delete;

  //! Shows `preview` on a head with reference point `center` and bounding-box diagonal
  //! `headSize`: every point is lifted off the scalp by lift(headSize) along its ray from
  //! `center`, so that the head's triangles do not hide it.
  void show(const tuft::FillSpanPreview& preview, const tuft::Vec3& center, double headSize);
  void hide();

  bool shown() const { return shown_; }
  //! Whether the shown span runs over the face (drawn in the warning colour).
  bool warning() const { return warning_; }
  //! The words shown in the view with a warning ("" without one).
  const QString& warningText() const { return warningText_; }
  //! The arc as drawn: one polyline.
  vtkPolyData* arc() const;
  //! The ghost roots as drawn: one point each.
  vtkPolyData* roots() const;
  //! How far the drawn points are off the scalp: 0.6 % of the head's diagonal.
  static double lift(double headSize) { return 0.006 * headSize; }

private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkPolyData> arc_;
  vtkSmartPointer<vtkPolyData> roots_;
  vtkSmartPointer<vtkActor> arcActor_;
  vtkSmartPointer<vtkActor> rootsActor_;
  vtkSmartPointer<vtkTextActor> text_;
  bool shown_ = false;
  bool warning_ = false;
  QString warningText_;
};

//! Why the generator refuses `fill` (its ends tufts of `project`, which must exist) on `head`,
//! in the panel's words (panelFillMessage); "" when it makes it.
QString fillRefusal(const tuft::Project& project, const tuft::HeadSurface& head,
                    const tuft::Fill& fill);

//! The face crossing's reason in the panel's words ("" for none).
QString faceCrossingText(const tuft::FaceCrossing& face);

//! A message of the generator or the project rules about a fill, in the fill panel's words:
//! T_A and T_B are the Start and End tuft, "set resample" is the Resample box, mW, mU and mD
//! are m_W, m_U and m_D, and the project's "fills[i]: " prefix goes (the panel shows one fill).
QString panelFillMessage(const QString& message);

} // namespace tuft::modeler
