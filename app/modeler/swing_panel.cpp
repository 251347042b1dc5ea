//! \file swing_panel.cpp
//! The Swing dock's panel: its button, the rock's spin boxes and the spring parameters.

#include "swing_panel.h"

#include "tuft/spring.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include <utility>

namespace tuft::modeler {

namespace {

// A value is reported when it is complete (Enter, an arrow, leaving the box), not for every
// key typed: each spring edit is an undo step.
QDoubleSpinBox* spinBox(double minimum, double maximum, double step, int decimals, double value,
                        const QString& tip) {
  auto* box = new QDoubleSpinBox;
  box->setDecimals(decimals);
  box->setRange(minimum, maximum);
  box->setSingleStep(step);
  box->setValue(value);
  box->setKeyboardTracking(false);
  box->setToolTip(tip);
  return box;
}

} // namespace

SwingPanel::SwingPanel(QAction* toggle, QWidget* parent) : QWidget(parent) {
  setObjectName("swingPanel");
  auto* column = new QVBoxLayout(this);

  button_ = new QToolButton;
  button_->setDefaultAction(toggle);
  button_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  button_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  // On in the selection colour, as the tool bar shows its checked buttons.
  button_->setStyleSheet("QToolButton { border: 1px solid palette(mid); border-radius: 3px; "
                         "padding: 5px; }"
                         "QToolButton:checked { background-color: palette(highlight); "
                         "color: palette(highlighted-text); border-color: palette(shadow); }");
  column->addWidget(button_);

  // The rock is the preview's own motion (the one `tuft swing` and the three-vrm comparison
  // use by default, docs/rig.md); it is not part of the hairstyle.
  const HeadRock rock;
  auto* head = new QGroupBox(tr("Head rock (preview only)"));
  auto* headForm = new QFormLayout(head);
  amplitude_ = spinBox(0, 60, 5, 0, rock.amplitudeDegrees,
                       tr("How far the head turns either way about the vertical"));
  amplitude_->setSuffix(tr(" °"));
  period_ = spinBox(0.2, 10, 0.1, 1, rock.period, tr("Seconds for one turn there and back"));
  period_->setSuffix(tr(" s"));
  headForm->addRow(tr("Amplitude"), amplitude_);
  headForm->addRow(tr("Period"), period_);
  column->addWidget(head);

  // The hairstyle's settings.spring: VRMC_springBone's parameters, for metres (rig_settings.h).
  const SpringSettings defaults;
  auto* spring = new QGroupBox(tr("Spring bones (saved)"));
  auto* springForm = new QFormLayout(spring);
  stiffness_ = spinBox(0, 4, 0.1, 2, defaults.stiffness,
                       tr("Pull back towards the rest shape (VRM stiffness, 0 to 4)"));
  gravity_ = spinBox(0, 2, 0.05, 2, defaults.gravityPower,
                     tr("Pull downwards (VRM gravityPower, 0 to 2)"));
  drag_ = spinBox(0, 1, 0.05, 2, defaults.dragForce,
                  tr("Damping of the motion (VRM dragForce, 0 to 1)"));
  springForm->addRow(tr("Stiffness"), stiffness_);
  springForm->addRow(tr("Gravity"), gravity_);
  springForm->addRow(tr("Drag"), drag_);
  column->addWidget(spring);

  note_ = new QLabel;
  note_->setWordWrap(true);
  note_->setObjectName("swingNote");
  column->addWidget(note_);
  column->addStretch(1);

  const auto valueChanged = qOverload<double>(&QDoubleSpinBox::valueChanged);
  for (QDoubleSpinBox* box : {amplitude_, period_})
    connect(box, valueChanged, this,
            [this] { emit rockChanged(amplitude_->value(), period_->value()); });
  connect(stiffness_, valueChanged, this,
          [this](double value) { emit springEdited("stiffness", value); });
  connect(gravity_, valueChanged, this,
          [this](double value) { emit springEdited("gravityPower", value); });
  connect(drag_, valueChanged, this,
          [this](double value) { emit springEdited("dragForce", value); });
  for (QDoubleSpinBox* box : {stiffness_, gravity_, drag_})
    connect(box, &QDoubleSpinBox::editingFinished, this, &SwingPanel::editingFinished);
}

void SwingPanel::setSpring(const SpringSettings& spring) {
  for (auto [box, value] :
       {std::pair{stiffness_, spring.stiffness}, std::pair{gravity_, spring.gravityPower},
        std::pair{drag_, spring.dragForce}}) {
    const QSignalBlocker blocker(box);
    box->setValue(value);
  }
}

void SwingPanel::setNote(const QString& note) {
  note_->setText(note);
}

QString SwingPanel::note() const {
  return note_->text();
}

} // namespace tuft::modeler
