#pragma once
//! \file swing_panel.h
//! The Swing dock's panel (docs/modeler.md, "Swing"): the button that turns the preview on
//! and off, the head's rock (amplitude and period, the preview's own: not saved), and the
//! hairstyle's spring-bone parameters (settings.spring: stiffness, gravity power, drag), which
//! are saved with it and exported with --spring-bones. The panel shows values and reports what
//! the user changed; the window makes the spring edits undoable.

#include "tuft/rig_settings.h"

#include <QString>
#include <QWidget>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QToolButton;

namespace tuft::modeler {

//! The Swing dock's panel.
class SwingPanel : public QWidget {
  Q_OBJECT
public:
  //! `toggle`: the window's Swing action, shown as the panel's button.
  explicit SwingPanel(QAction* toggle, QWidget* parent = nullptr);

  //! Shows the hairstyle's spring parameters without reporting a change.
  void setSpring(const tuft::SpringSettings& spring);
  //! A line under the controls (what the preview is doing).
  void setNote(const QString& note);
  QString note() const;

  QToolButton* swingButton() const { return button_; }
  QDoubleSpinBox* amplitudeBox() const { return amplitude_; }
  QDoubleSpinBox* periodBox() const { return period_; }
  QDoubleSpinBox* stiffnessBox() const { return stiffness_; }
  QDoubleSpinBox* gravityBox() const { return gravity_; }
  QDoubleSpinBox* dragBox() const { return drag_; }

signals:
  //! The user changed the head's rock.
  void rockChanged(double amplitudeDegrees, double period);
  //! The user changed one spring parameter: "stiffness", "gravityPower" or "dragForce".
  void springEdited(const QString& field, double value);
  //! The user left a spin box: the end of one edit.
  void editingFinished();

private:
  QToolButton* button_;
  QDoubleSpinBox* amplitude_;
  QDoubleSpinBox* period_;
  QDoubleSpinBox* stiffness_;
  QDoubleSpinBox* gravity_;
  QDoubleSpinBox* drag_;
  QLabel* note_;
};

} // namespace tuft::modeler
