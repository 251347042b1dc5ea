#include "panels.h"

#include "tuft/edits.h"
#include "tuft/keep_outside.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <limits>

namespace tuft::modeler {

namespace {

QColor toQColor(const Color& c) {
  return QColor(c.r, c.g, c.b);
}

Color fromQColor(const QColor& c) {
  Color color;
  color.r = static_cast<std::uint8_t>(c.red());
  color.g = static_cast<std::uint8_t>(c.green());
  color.b = static_cast<std::uint8_t>(c.blue());
  return color;
}

} // namespace

SliderSpin::SliderSpin(int minimum, int maximum, QWidget* parent)
    : QWidget(parent), slider_(new QSlider(Qt::Horizontal, this)), spin_(new QSpinBox(this)) {
  slider_->setRange(minimum, maximum);
  spin_->setRange(minimum, maximum);
  slider_->setPageStep(10);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(slider_, 1);
  layout->addWidget(spin_);
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    const QSignalBlocker block(spin_);
    spin_->setValue(value);
    emit valueChanged(value);
  });
  connect(spin_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int value) {
    const QSignalBlocker block(slider_);
    slider_->setValue(value);
    emit valueChanged(value);
  });
  connect(slider_, &QSlider::sliderReleased, this, &SliderSpin::editingFinished);
  connect(spin_, &QSpinBox::editingFinished, this, &SliderSpin::editingFinished);
}

int SliderSpin::value() const {
  return spin_->value();
}

void SliderSpin::setSliderWidth(int width) {
  slider_->setMaximumWidth(width);
}

void SliderSpin::setValue(int value) {
  const QSignalBlocker blockSlider(slider_);
  const QSignalBlocker blockSpin(spin_);
  slider_->setValue(value);
  spin_->setValue(value);
}

ColorButton::ColorButton(QWidget* parent) : QPushButton(parent) {
  setColor(color_);
  connect(this, &QPushButton::clicked, this, [this] {
    const QColor chosen = QColorDialog::getColor(toQColor(color_), this, tr("Tuft colour"));
    if (!chosen.isValid()) return;
    setColor(fromQColor(chosen));
    emit colorChosen(color_);
  });
}

void ColorButton::setColor(const Color& color) {
  color_ = color;
  const QColor c = toQColor(color);
  setText(c.name());
  // Readable text on any swatch.
  const QString text = c.lightness() > 140 ? "#000000" : "#ffffff";
  setStyleSheet(QString("QPushButton { background-color: %1; color: %2; }").arg(c.name(), text));
}

DefaultsPanel::DefaultsPanel(QWidget* parent)
    : QWidget(parent), d_(new SliderSpin), p_(new SliderSpin), color_(new ColorButton) {
  d_->setValue(50);
  p_->setValue(50);
  d_->setSliderWidth(110);
  p_->setSliderWidth(110);
  d_->setToolTip(tr("Maximum diameter d of the tufts the draw tool makes"));
  p_->setToolTip(tr("Position p of their maximum diameter (small: near the root)"));
  color_->setToolTip(tr("Colour of the tufts the draw tool makes"));
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 0, 4, 0);
  row->addWidget(new QLabel(tr("New tufts:  d")));
  row->addWidget(d_);
  row->addSpacing(8);
  row->addWidget(new QLabel(tr("p")));
  row->addWidget(p_);
  row->addSpacing(8);
  row->addWidget(color_);
  row->addSpacing(16);
  row->addWidget(new QLabel(tr("Plane:")));
  const QStringList labels = {tr("Camera"), tr("X"), tr("Y"), tr("Z")};
  const QStringList tips = {tr("Plane facing the camera (C)"), tr("Plane normal along X (X)"),
                            tr("Plane normal along Y (Y)"), tr("Plane normal along Z (Z)")};
  for (int i = 0; i < labels.size(); ++i) {
    auto* button = new QPushButton(labels[i]);
    button->setToolTip(tips[i]);
    button->setFocusPolicy(Qt::NoFocus);
    connect(button, &QPushButton::clicked, this, [this, i] { emit snapRequested(i); });
    row->addWidget(button);
  }
  row->addStretch(1);
  connect(d_, &SliderSpin::valueChanged, this, &DefaultsPanel::changed);
  connect(p_, &SliderSpin::valueChanged, this, &DefaultsPanel::changed);
  connect(color_, &ColorButton::colorChosen, this, &DefaultsPanel::changed);
}

int DefaultsPanel::d() const {
  return d_->value();
}
int DefaultsPanel::p() const {
  return p_->value();
}
Color DefaultsPanel::color() const {
  return color_->color();
}

namespace {

// A spin box for one style value: changes are reported when a value is complete (Enter,
// an arrow, leaving the box), not for every key typed, since each one re-sweeps the tuft.
QDoubleSpinBox* styleSpinBox(double minimum, double maximum, double step, int decimals,
                             const QString& tip) {
  auto* box = new QDoubleSpinBox;
  box->setDecimals(decimals);
  box->setRange(minimum, maximum);
  box->setSingleStep(step);
  box->setKeyboardTracking(false);
  box->setToolTip(tip);
  return box;
}

// The margin box of "Keep outside the head" (docs/modeler.md): world units, which are
// centimetres on the bundled heads.
QDoubleSpinBox* outsideMarginSpinBox() {
  QDoubleSpinBox* box = styleSpinBox(0.0, kMaxOutsideMargin, 0.05, 2,
                                     QObject::tr("Least distance of the hair from the head"));
  box->setSuffix(QObject::tr(" cm"));
  return box;
}

void selectData(QComboBox* box, int data) {
  const int index = box->findData(data);
  if (index >= 0) box->setCurrentIndex(index);
}

} // namespace

TuftPanel::TuftPanel(QWidget* parent)
    : QGroupBox(tr("Tuft"), parent), info_(new QLabel), name_(new QLineEdit), d_(new SliderSpin),
      p_(new SliderSpin), profile_(new QComboBox), curveEditor_(new QWidget),
      curveTable_(new QTableWidget(0, 2)), addCurveValue_(new QPushButton(tr("Add value"))),
      removeCurveValue_(new QPushButton(tr("Remove value"))), color_(new ColorButton),
      shape_(new QComboBox),
      flatness_(styleSpinBox(0.0, 1.0, 0.05, 3,
                             tr("Squash of the cross-section along the scalp normal (0..1; "
                                "1: a tenth as thick as wide). Not used by Round"))),
      twist_(styleSpinBox(-kMaxTwistDegrees, kMaxTwistDegrees, 15.0, 1,
                          tr("Turn of the cross-section from the root to the tip, in degrees"))),
      curlKind_(new QComboBox),
      curlAmplitude_(styleSpinBox(0.0, kMaxCurlAmplitude, 0.1, 3,
                                  tr("Distance of the curled centre line from the stroke, in "
                                     "units of the diameter D (0..10)"))),
      curlTurns_(styleSpinBox(-kMaxCurlTurns, kMaxCurlTurns, 0.5, 3,
                              tr("Waves or turns from the start to the tip; the sign is the "
                                 "direction"))),
      curlStart_(styleSpinBox(0.0, 0.99, 0.05, 3,
                              tr("Where the curl starts: 0 at the root, towards 1 at the tip"))),
      keepOutside_(new QCheckBox(tr("Keep outside the head"))),
      outsideMargin_(outsideMarginSpinBox()) {
  keepOutside_->setToolTip(tr("Lift the tuft's stroke out of the head where it dips into it, "
                              "to the margin"));
  info_->setWordWrap(true);
  profile_->addItem(tr("Smooth"), static_cast<int>(ProfileShape::Smooth));
  profile_->addItem(tr("Linear"), static_cast<int>(ProfileShape::Linear));
  profile_->addItem(tr("Curve"), static_cast<int>(ProfileShape::Curve));
  profile_->setToolTip(tr("Rise and fall of the diameter; Curve: the values below"));
  for (CrossSectionShape shape :
       {CrossSectionShape::Round, CrossSectionShape::Ellipse, CrossSectionShape::Triangle,
        CrossSectionShape::Diamond, CrossSectionShape::Crescent}) {
    QString name = QString::fromLatin1(crossSectionName(shape));
    name[0] = name[0].toUpper();
    shape_->addItem(name, static_cast<int>(shape));
  }
  shape_->setToolTip(tr("Cross-section of the tuft"));
  for (CurlKind kind : {CurlKind::None, CurlKind::Wave, CurlKind::Spiral}) {
    QString name = QString::fromLatin1(curlName(kind));
    name[0] = name[0].toUpper();
    curlKind_->addItem(name, static_cast<int>(kind));
  }
  curlKind_->setToolTip(tr("Wave: side to side across the scalp; spiral: around the stroke"));
  twist_->setSuffix(tr(" deg"));

  curveTable_->setHorizontalHeaderLabels({tr("Position"), tr("Diameter")});
  curveTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  curveTable_->verticalHeader()->setVisible(false);
  curveTable_->setSelectionMode(QAbstractItemView::NoSelection);
  curveTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  curveTable_->setMaximumHeight(160);
  curveTable_->setToolTip(tr("The profile curve: diameters relative to d at evenly spaced "
                             "positions along the tuft (0 and 1 are always 0)"));
  addCurveValue_->setToolTip(tr("One more value, keeping the curve's shape"));
  removeCurveValue_->setToolTip(tr("One value less, keeping the curve's shape"));

  d_->setToolTip(tr("Maximum diameter d (1..100)"));
  p_->setToolTip(tr("Position p of the maximum diameter (1..100; small: near the root)"));
  auto* form = new QFormLayout(this);
  form->addRow(info_);
  form->addRow(tr("Name"), name_);
  form->addRow(tr("d"), d_);
  form->addRow(tr("p"), p_);
  form->addRow(tr("Profile"), profile_);
  auto* curveLayout = new QVBoxLayout(curveEditor_);
  curveLayout->setContentsMargins(0, 0, 0, 0);
  curveLayout->addWidget(curveTable_);
  auto* curveButtons = new QHBoxLayout;
  curveButtons->addWidget(addCurveValue_);
  curveButtons->addWidget(removeCurveValue_);
  curveLayout->addLayout(curveButtons);
  form->addRow(curveEditor_);
  form->addRow(tr("Colour"), color_);
  form->addRow(tr("Cross-section"), shape_);
  form->addRow(tr("Flatness"), flatness_);
  form->addRow(tr("Twist"), twist_);
  form->addRow(tr("Curl"), curlKind_);
  form->addRow(tr("Amplitude"), curlAmplitude_);
  form->addRow(tr("Turns"), curlTurns_);
  form->addRow(tr("Curl start"), curlStart_);
  form->addRow(keepOutside_);
  form->addRow(tr("Margin"), outsideMargin_);

  connect(name_, &QLineEdit::editingFinished, this, [this] {
    if (name_->isModified()) {
      name_->setModified(false);
      emit nameEdited(name_->text());
    }
  });
  connect(d_, &SliderSpin::valueChanged, this, &TuftPanel::dChanged);
  connect(p_, &SliderSpin::valueChanged, this, &TuftPanel::pChanged);
  connect(d_, &SliderSpin::editingFinished, this, &TuftPanel::editingFinished);
  connect(p_, &SliderSpin::editingFinished, this, &TuftPanel::editingFinished);
  // currentIndexChanged rather than activated: setTuft blocks the boxes' signals, so only
  // the user's (or a test's) choice arrives here.
  connect(profile_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int index) {
    updateEnabled();
    emit profileChanged(static_cast<ProfileShape>(profile_->itemData(index).toInt()));
  });
  connect(color_, &ColorButton::colorChosen, this, &TuftPanel::colorChosen);
  connect(shape_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int index) {
    updateEnabled();
    emit shapeChanged(static_cast<CrossSectionShape>(shape_->itemData(index).toInt()));
  });
  connect(curlKind_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int index) {
    updateEnabled();
    emit curlKindChanged(static_cast<CurlKind>(curlKind_->itemData(index).toInt()));
  });
  const auto valueChanged = qOverload<double>(&QDoubleSpinBox::valueChanged);
  connect(flatness_, valueChanged, this, &TuftPanel::flatnessChanged);
  connect(twist_, valueChanged, this, &TuftPanel::twistChanged);
  connect(curlAmplitude_, valueChanged, this, &TuftPanel::curlAmplitudeChanged);
  connect(curlTurns_, valueChanged, this, &TuftPanel::curlTurnsChanged);
  connect(curlStart_, valueChanged, this, &TuftPanel::curlStartChanged);
  for (QDoubleSpinBox* box :
       {flatness_, twist_, curlAmplitude_, curlTurns_, curlStart_, outsideMargin_})
    connect(box, &QDoubleSpinBox::editingFinished, this, &TuftPanel::editingFinished);
  connect(keepOutside_, &QCheckBox::toggled, this, [this](bool on) {
    updateEnabled();
    emit keepOutsideChanged(on ? std::optional<double>(outsideMargin_->value()) : std::nullopt,
                            false);
  });
  connect(outsideMargin_, valueChanged, this, [this](double margin) {
    if (keepOutside_->isChecked()) emit keepOutsideChanged(margin, true);
  });
  connect(addCurveValue_, &QPushButton::clicked, this, [this] {
    if (curve_.empty() || curve_.size() >= kMaxProfileCurveValues) return;
    emit profileCurveChanged(resampleProfileCurve(curve_, curve_.size() + 1), true);
  });
  connect(removeCurveValue_, &QPushButton::clicked, this, [this] {
    if (curve_.size() <= kMinProfileCurveValues) return;
    emit profileCurveChanged(resampleProfileCurve(curve_, curve_.size() - 1), true);
  });
  setTuft(nullptr, false);
}

QDoubleSpinBox* TuftPanel::profileCurveValueBox(int row) const {
  if (row < 0 || row >= curveTable_->rowCount()) return nullptr;
  return qobject_cast<QDoubleSpinBox*>(curveTable_->cellWidget(row, 1));
}

void TuftPanel::showProfileCurve(const std::vector<double>& values) {
  curve_ = values;
  const int rows = static_cast<int>(values.size());
  if (curveTable_->rowCount() != rows) {
    curveTable_->setRowCount(rows);
    for (int row = 0; row < rows; ++row) {
      const double s = curvePosition(static_cast<std::size_t>(row), values.size());
      auto* position = new QTableWidgetItem(QString::number(s, 'f', 3));
      position->setFlags(Qt::ItemIsEnabled);
      curveTable_->setItem(row, 0, position);
      QDoubleSpinBox* box =
          styleSpinBox(kMinProfileCurveValue, 1.0, 0.05, 3, tr("Diameter relative to d"));
      box->setFrame(false);
      connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
              [this, row](double value) {
                if (static_cast<std::size_t>(row) >= curve_.size()) return;
                std::vector<double> edited = curve_;
                edited[static_cast<std::size_t>(row)] = value;
                emit profileCurveChanged(edited, false);
              });
      connect(box, &QDoubleSpinBox::editingFinished, this, &TuftPanel::editingFinished);
      curveTable_->setCellWidget(row, 1, box);
    }
  }
  for (int row = 0; row < rows; ++row) {
    QDoubleSpinBox* box = profileCurveValueBox(row);
    const QSignalBlocker block(box);
    box->setValue(values[static_cast<std::size_t>(row)]);
  }
}

void TuftPanel::updateEnabled() {
  for (QWidget* w : std::initializer_list<QWidget*>{name_, d_, p_, profile_, color_, shape_,
                                                    flatness_, twist_, curlKind_, keepOutside_})
    w->setEnabled(editable_);
  outsideMargin_->setEnabled(editable_ && keepOutside_->isChecked());
  const auto profile = static_cast<ProfileShape>(profile_->currentData().toInt());
  const bool curve = editable_ && profile == ProfileShape::Curve;
  // p places the maximum of the smooth and linear profiles only.
  p_->setEnabled(editable_ && !curve);
  curveTable_->setEnabled(curve);
  curveEditor_->setVisible(profile == ProfileShape::Curve);
  const auto count = static_cast<std::size_t>(curveTable_->rowCount());
  addCurveValue_->setEnabled(curve && count < kMaxProfileCurveValues);
  removeCurveValue_->setEnabled(curve && count > kMinProfileCurveValues);
  const auto shape = static_cast<CrossSectionShape>(shape_->currentData().toInt());
  flatness_->setEnabled(editable_ && shape != CrossSectionShape::Round);
  const auto kind = static_cast<CurlKind>(curlKind_->currentData().toInt());
  for (QWidget* w : std::initializer_list<QWidget*>{curlAmplitude_, curlTurns_, curlStart_})
    w->setEnabled(editable_ && kind != CurlKind::None);
}

void TuftPanel::setTuft(const Tuft* tuft, bool editable, const QString& note) {
  const QSignalBlocker blockName(name_);
  const QSignalBlocker blockProfile(profile_);
  const QSignalBlocker blockShape(shape_);
  const QSignalBlocker blockCurl(curlKind_);
  const QSignalBlocker blockFlatness(flatness_);
  const QSignalBlocker blockTwist(twist_);
  const QSignalBlocker blockAmplitude(curlAmplitude_);
  const QSignalBlocker blockTurns(curlTurns_);
  const QSignalBlocker blockStart(curlStart_);
  const QSignalBlocker blockKeepOutside(keepOutside_);
  const QSignalBlocker blockMargin(outsideMargin_);
  editable_ = tuft && editable;
  // Without a tuft the (disabled) fields show a new tuft's values, never those of the last
  // tuft shown, which may be gone.
  static const Tuft kNone;
  const Tuft& shown = tuft ? *tuft : kNone;
  if (tuft) {
    QString text = tr("Tuft %1: %2 control points").arg(tuft->id).arg(tuft->points.size());
    if (!note.isEmpty()) text += "\n" + note;
    info_->setText(text);
    if (!name_->hasFocus() || !editable) name_->setText(QString::fromStdString(tuft->name));
  } else {
    info_->setText(tr("No tuft selected. Click a tuft in the view or the list."));
    name_->clear();
  }
  name_->setModified(false);
  d_->setValue(shown.d);
  p_->setValue(shown.p);
  selectData(profile_, static_cast<int>(shown.profile));
  // Kept under the other profiles too (docs/styles.md); a tuft without one gets its
  // starting curve when Curve is chosen.
  showProfileCurve(shown.profileCurve);
  color_->setColor(shown.color);
  const TuftStyle& style = shown.style;
  selectData(shape_, static_cast<int>(style.shape));
  flatness_->setValue(style.flatness);
  twist_->setValue(style.twist);
  selectData(curlKind_, static_cast<int>(style.curl.kind));
  curlAmplitude_->setValue(style.curl.amplitude);
  curlTurns_->setValue(style.curl.turns);
  curlStart_->setValue(style.curl.start);
  // Without a tuft: what a drawn tuft gets (tools.cpp); unticked, the margin ticking gives.
  const std::optional<double> keep = tuft ? shown.keepOutside : kDefaultOutsideMargin;
  keepOutside_->setChecked(keep.has_value());
  outsideMargin_->setValue(keep.value_or(kDefaultOutsideMargin));
  updateEnabled();
}

FillPanel::FillPanel(QWidget* parent)
    : QGroupBox(tr("Fill"), parent), info_(new QLabel), start_(new QComboBox), end_(new QComboBox),
      mW_(new SliderSpin), mU_(new SliderSpin), mD_(new SliderSpin),
      random_(new QCheckBox(tr("Random placement"))), seed_(new QSpinBox),
      resample_(new QCheckBox(tr("Resample to one point count"))),
      followScalp_(new QCheckBox(tr("Crown and neck tufts follow the scalp"))),
      keepOutside_(new QCheckBox(tr("Keep outside the head"))),
      outsideMargin_(outsideMarginSpinBox()), direction_(new QComboBox), note_(new QLabel),
      fullCircle_(new QPushButton(tr("Go once around"))), create_(new QPushButton(tr("New fill"))),
      delete_(new QPushButton(tr("Delete"))), bake_(new QPushButton(tr("Bake"))) {
  info_->setWordWrap(true);
  seed_->setRange(0, std::numeric_limits<int>::max());
  mW_->setToolTip(tr("m_W: density around the head, between the two tufts"));
  mU_->setToolTip(tr("m_U: density towards the crown"));
  mD_->setToolTip(tr("m_D: density towards the neck"));
  resample_->setToolTip(tr("Resample both tufts to the same number of points by arc length "
                           "when their point counts differ"));
  followScalp_->setToolTip(tr("Crown and neck tufts keep each point's height above the scalp "
                              "instead of being rotated rigidly about H (which can carry them "
                              "into a narrow nape)"));
  create_->setToolTip(tr("Make a new fill between the chosen tufts"));
  bake_->setToolTip(tr("Turn this fill's tufts into ordinary, editable tufts"));
  // Counter-clockwise seen from above is the paper's rule (4.1) and the file format's default.
  direction_->addItem(tr("Counter-clockwise (seen from above)"),
                      static_cast<int>(FillDirection::CounterClockwise));
  direction_->addItem(tr("Clockwise (seen from above)"),
                      static_cast<int>(FillDirection::Clockwise));
  direction_->addItem(tr("The shorter way"), static_cast<int>(FillDirection::Shorter));
  direction_->setToolTip(tr("Which way round the head the fill goes from the Start tuft to the "
                            "End tuft; the view shows the span while you choose"));
  note_->setWordWrap(true);
  note_->hide();
  fullCircle_->setToolTip(tr("Make this fill go once around the head from its Start tuft"));
  fullCircle_->hide();
  mW_->setValue(50);
  mU_->setValue(1);
  mD_->setValue(1);
  seed_->setValue(1);
  // New fills made here follow the scalp: rigid crown and neck tufts stand off a real head
  // (docs/generator.md, "Following the scalp"); the file format's default stays the paper's.
  followScalp_->setChecked(true);
  auto* form = new QFormLayout(this);
  form->addRow(info_);
  form->addRow(tr("Start tuft"), start_);
  form->addRow(tr("End tuft"), end_);
  form->addRow(tr("Direction"), direction_);
  form->addRow(note_);
  form->addRow(fullCircle_);
  form->addRow(tr("m_W"), mW_);
  form->addRow(tr("m_U"), mU_);
  form->addRow(tr("m_D"), mD_);
  auto* randomRow = new QHBoxLayout;
  randomRow->addWidget(random_);
  randomRow->addWidget(new QLabel(tr("Seed")));
  randomRow->addWidget(seed_, 1);
  form->addRow(randomRow);
  form->addRow(resample_);
  form->addRow(followScalp_);
  keepOutside_->setToolTip(tr("Lift the fill's tufts out of the head where they dip into it, "
                              "to the margin"));
  auto* outsideRow = new QHBoxLayout;
  outsideRow->addWidget(keepOutside_);
  outsideRow->addWidget(outsideMargin_, 1);
  form->addRow(outsideRow);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(create_);
  buttons->addWidget(delete_);
  buttons->addWidget(bake_);
  form->addRow(buttons);

  const std::pair<SliderSpin*, QString> densities[] = {{mW_, "mW"}, {mU_, "mU"}, {mD_, "mD"}};
  for (const auto& [control, name] : densities) {
    connect(control, &SliderSpin::valueChanged, this, [this, name = name] { emit edited(name); });
    connect(control, &SliderSpin::editingFinished, this, &FillPanel::editingFinished);
  }
  const auto oneShot = [this] { emit edited(QString()); };
  connect(start_, qOverload<int>(&QComboBox::activated), this, oneShot);
  connect(end_, qOverload<int>(&QComboBox::activated), this, oneShot);
  connect(direction_, qOverload<int>(&QComboBox::activated), this, oneShot);
  for (QComboBox* box : {start_, end_, direction_})
    connect(box, qOverload<int>(&QComboBox::activated), this, &FillPanel::endsChosen);
  connect(fullCircle_, &QPushButton::clicked, this, &FillPanel::fullCircleConfirmed);
  connect(random_, &QCheckBox::toggled, this, oneShot);
  connect(resample_, &QCheckBox::toggled, this, oneShot);
  connect(followScalp_, &QCheckBox::toggled, this, oneShot);
  connect(keepOutside_, &QCheckBox::toggled, this, [this] {
    outsideMargin_->setEnabled(hasFill_ && keepOutside_->isChecked());
    emit edited(QString());
  });
  connect(outsideMargin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
    if (keepOutside_->isChecked()) emit edited("outsideMargin");
  });
  connect(outsideMargin_, &QDoubleSpinBox::editingFinished, this, &FillPanel::editingFinished);
  connect(seed_, qOverload<int>(&QSpinBox::valueChanged), this, [this] { emit edited("seed"); });
  connect(seed_, &QSpinBox::editingFinished, this, &FillPanel::editingFinished);
  connect(create_, &QPushButton::clicked, this, &FillPanel::createRequested);
  connect(delete_, &QPushButton::clicked, this, &FillPanel::deleteRequested);
  connect(bake_, &QPushButton::clicked, this, &FillPanel::bakeRequested);
  setFill(nullptr);
}

void FillPanel::setTuftChoices(const std::vector<std::pair<std::int32_t, QString>>& choices) {
  // Refilling two combo boxes of a thousand tufts on every slider step would cost more
  // than the re-sweep.
  if (choices == choices_) return;
  choices_ = choices;
  for (QComboBox* box : {start_, end_}) {
    const QSignalBlocker block(box);
    const QVariant current = box->currentData();
    box->clear();
    for (const auto& [id, label] : choices) box->addItem(label, id);
    const int index = box->findData(current);
    box->setCurrentIndex(index >= 0 ? index : (box->count() > 0 ? 0 : -1));
  }
  create_->setEnabled(!choices.empty());
}

void FillPanel::selectId(QComboBox* box, std::int32_t id) {
  const QSignalBlocker block(box);
  const int index = box->findData(id);
  if (index >= 0) box->setCurrentIndex(index);
}

void FillPanel::setEnds(std::int32_t start, std::int32_t end) {
  selectId(start_, start);
  selectId(end_, end);
}

void FillPanel::setFill(const Fill* fill, const QString& summary) {
  hasFill_ = fill != nullptr;
  delete_->setEnabled(hasFill_);
  bake_->setEnabled(hasFill_);
  {
    // Without a fill: what New fill gives (mainwindow_edits.cpp).
    const QSignalBlocker blockKeepOutside(keepOutside_);
    const QSignalBlocker blockMargin(outsideMargin_);
    const std::optional<double> keep = fill ? fill->keepOutside : kDefaultOutsideMargin;
    keepOutside_->setChecked(keep.has_value());
    outsideMargin_->setValue(keep.value_or(kDefaultOutsideMargin));
    keepOutside_->setEnabled(hasFill_);
    outsideMargin_->setEnabled(hasFill_ && keep.has_value());
  }
  if (!fill) {
    info_->setText(tr("No fill selected. Choose two tufts with the same number of points (or "
                      "one tuft twice, for once around the head) and press New fill."));
    return;
  }
  QString text = tr("Fill %1").arg(fill->id);
  if (!fill->name.empty()) text += ": " + QString::fromStdString(fill->name);
  if (!summary.isEmpty()) text += "\n" + summary;
  info_->setText(text);
  selectId(start_, fill->start);
  selectId(end_, fill->end);
  selectId(direction_, static_cast<int>(fill->direction));
  mW_->setValue(fill->mW);
  mU_->setValue(fill->mU);
  mD_->setValue(fill->mD);
  const QSignalBlocker blockRandom(random_);
  const QSignalBlocker blockSeed(seed_);
  const QSignalBlocker blockResample(resample_);
  const QSignalBlocker blockFollowScalp(followScalp_);
  random_->setChecked(fill->random);
  seed_->setValue(
      static_cast<int>(std::min<std::uint32_t>(fill->seed, std::numeric_limits<int>::max())));
  resample_->setChecked(fill->resample);
  followScalp_->setChecked(fill->followScalp);
}

Fill FillPanel::values() const {
  Fill fill;
  fill.start = start_->currentData().isValid() ? start_->currentData().toInt() : 0;
  fill.end = end_->currentData().isValid() ? end_->currentData().toInt() : 0;
  fill.mW = mW_->value();
  fill.mU = mU_->value();
  fill.mD = mD_->value();
  fill.random = random_->isChecked();
  fill.seed = static_cast<std::uint32_t>(seed_->value());
  fill.resample = resample_->isChecked();
  fill.followScalp = followScalp_->isChecked();
  if (keepOutside_->isChecked()) fill.keepOutside = outsideMargin_->value();
  if (direction_->currentData().isValid())
    fill.direction = static_cast<FillDirection>(direction_->currentData().toInt());
  return fill;
}

void FillPanel::setNote(const QString& text, bool warning) {
  // Called on every edit: a style sheet set again would restyle the panel each time.
  if (text == note_->text() && warning == noteWarning_) return;
  noteWarning_ = warning;
  note_->setText(text);
  note_->setStyleSheet(warning ? "color: #c62828; font-weight: bold" : QString());
  note_->setVisible(!text.isEmpty());
}

void FillPanel::offerFullCircle(bool offer) {
  fullCircle_->setVisible(offer);
}

namespace {

// The application's filter for keepWheelForScrolling: it sees every event before its widget.
class WheelGuard : public QObject {
public:
  explicit WheelGuard(QWidget* area) : QObject(area), area_(area) {
    for (QWidget* w : area->findChildren<QWidget*>())
      if (isValueControl(w)) noWheelFocus(w);
  }

  // Qt gives a combo box (focus policy Qt::WheelFocus) the focus on a wheel step before any
  // filter sees the step: the focus comes from a click or Tab instead.
  static void noWheelFocus(QWidget* control) {
    if (control->focusPolicy() == Qt::WheelFocus) control->setFocusPolicy(Qt::StrongFocus);
  }

  static bool isValueControl(QWidget* w) {
    return qobject_cast<QComboBox*>(w) || qobject_cast<QAbstractSpinBox*>(w) ||
           qobject_cast<QAbstractSlider*>(w);
  }

protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::Polish && event->type() != QEvent::Wheel) return false;
    auto* control = qobject_cast<QWidget*>(watched);
    if (!control || !isValueControl(control) || !area_->isAncestorOf(control)) return false;
    if (event->type() == QEvent::Polish) {
      noWheelFocus(control); // a control added later
      return false;
    }
    if (control->hasFocus()) return false;
    // Ignored and filtered, the wheel step goes on to the parents: the scroll area scrolls.
    event->ignore();
    return true;
  }

private:
  QWidget* area_;
};

} // namespace

void keepWheelForScrolling(QWidget* area) {
  qApp->installEventFilter(new WheelGuard(area));
}

} // namespace tuft::modeler
