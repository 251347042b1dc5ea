#pragma once
//! \file transform_panel.h
//! The Transform panel (docs/modeler.md, "Many tufts at once"): a move, a turn about an axis
//! through H and a scale about H, applied to every selected drawn tuft at once with their
//! roots kept on the scalp (tuft/selection_edits.h). The panel shows values and reports what
//! the user asked for; the window makes it one undo step.

#include "tuft/selection_edits.h"

#include <QGroupBox>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace tuft::modeler {

//! The Transform panel.
class TransformPanel : public QGroupBox {
  Q_OBJECT
public:
  explicit TransformPanel(QWidget* parent = nullptr);

  //! How many drawn tufts the transform would apply to (0 disables the panel), and why none
  //! when it is 0 and there is a reason (locked tufts).
  void setTargets(int count, const QString& note = {});
  //! The transform as the panel shows it.
  tuft::SelectionTransform values() const;
  //! Back to the identity (no move, no turn, 100 %).
  void reset();

  QDoubleSpinBox* moveBox(int axis) const { return move_[axis]; }
  QComboBox* axisBox() const { return axis_; }
  QDoubleSpinBox* turnBox() const { return turn_; }
  QDoubleSpinBox* scaleBox() const { return scale_; }
  QPushButton* applyButton() const { return apply_; }
  QPushButton* resetButton() const { return reset_; }

signals:
  //! Apply was pressed with a transform that changes something.
  void applyRequested(const tuft::SelectionTransform& transform);

private:
  QDoubleSpinBox* move_[3];
  QComboBox* axis_;
  QDoubleSpinBox* turn_;
  QDoubleSpinBox* scale_;
  QPushButton* apply_;
  QPushButton* reset_;
  QLabel* note_;
};

} // namespace tuft::modeler
