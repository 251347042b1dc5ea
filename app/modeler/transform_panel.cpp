#include "transform_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace tuft::modeler {

namespace {

// The axes a turn can be about, through H: the combo box's items, in order.
constexpr tuft::Vec3 kAxes[] = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};

} // namespace

TransformPanel::TransformPanel(QWidget* parent) : QGroupBox(tr("Transform selection"), parent) {
  setObjectName("transformPanel");
  auto* form = new QFormLayout(this);
  auto* moveRow = new QWidget;
  auto* moveLayout = new QHBoxLayout(moveRow);
  moveLayout->setContentsMargins(0, 0, 0, 0);
  const char* names[] = {"moveX", "moveY", "moveZ"};
  const char* prefixes[] = {"x ", "y ", "z "};
  for (int axis = 0; axis < 3; ++axis) {
    move_[axis] = new QDoubleSpinBox;
    move_[axis]->setObjectName(names[axis]);
    move_[axis]->setRange(-100.0, 100.0);
    move_[axis]->setDecimals(2);
    move_[axis]->setSingleStep(0.5);
    move_[axis]->setPrefix(prefixes[axis]);
    move_[axis]->setToolTip(tr("Move along the axis (cm on the bundled heads); the roots slide "
                               "over the scalp"));
    moveLayout->addWidget(move_[axis]);
  }
  form->addRow(tr("Move"), moveRow);
  axis_ = new QComboBox;
  axis_->setObjectName("turnAxis");
  axis_->addItems({tr("Z: round the head"), tr("X: front to back"), tr("Y: side to side")});
  form->addRow(tr("Turn about"), axis_);
  turn_ = new QDoubleSpinBox;
  turn_->setObjectName("turnDegrees");
  turn_->setRange(-360.0, 360.0);
  turn_->setDecimals(1);
  turn_->setSingleStep(5.0);
  turn_->setSuffix(tr(" deg"));
  turn_->setToolTip(tr("Turn about the axis through the head's centre H"));
  form->addRow(tr("Turn"), turn_);
  scale_ = new QDoubleSpinBox;
  scale_->setObjectName("scalePercent");
  scale_->setRange(1.0, 1000.0);
  scale_->setDecimals(1);
  scale_->setSingleStep(5.0);
  scale_->setValue(100.0);
  scale_->setSuffix(tr(" %"));
  scale_->setToolTip(tr("Scale each tuft about its root (longer or shorter)"));
  form->addRow(tr("Scale"), scale_);
  auto* buttons = new QWidget;
  auto* buttonLayout = new QHBoxLayout(buttons);
  buttonLayout->setContentsMargins(0, 0, 0, 0);
  apply_ = new QPushButton(tr("Apply"));
  apply_->setObjectName("applyTransform");
  reset_ = new QPushButton(tr("Reset"));
  reset_->setObjectName("resetTransform");
  buttonLayout->addWidget(apply_);
  buttonLayout->addWidget(reset_);
  form->addRow(buttons);
  note_ = new QLabel;
  note_->setWordWrap(true);
  form->addRow(note_);
  connect(apply_, &QPushButton::clicked, this, [this] {
    const SelectionTransform transform = values();
    if (!transform.isIdentity()) emit applyRequested(transform);
  });
  connect(reset_, &QPushButton::clicked, this, &TransformPanel::reset);
  setTargets(0);
}

void TransformPanel::setTargets(int count, const QString& note) {
  setEnabled(count > 0);
  setTitle(count > 1 ? tr("Transform %1 tufts").arg(count) : tr("Transform selection"));
  note_->setText(count > 0        ? QString()
                 : note.isEmpty() ? tr("Select drawn tufts to transform them")
                                  : note);
}

SelectionTransform TransformPanel::values() const {
  SelectionTransform t;
  t.offset = {move_[0]->value(), move_[1]->value(), move_[2]->value()};
  t.axis = kAxes[std::max(0, axis_->currentIndex())];
  t.turnDegrees = turn_->value();
  t.scale = scale_->value() / 100.0;
  return t;
}

void TransformPanel::reset() {
  for (QDoubleSpinBox* box : move_) box->setValue(0.0);
  turn_->setValue(0.0);
  scale_->setValue(100.0);
}

} // namespace tuft::modeler
