#pragma once
//! \file panels.h
//! The side panels: defaults for new tufts, the properties of the selected tuft, and the
//! fill generator's inputs. Panels only show values and report what the user changed; the
//! window turns the reports into undoable edits.

#include "tuft/project.h"

#include <QGroupBox>
#include <QPushButton>
#include <QString>
#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSlider;
class QSpinBox;
class QTableWidget;

namespace tuft::modeler {

//! A slider and a spin box showing one integer (1..100 by default).
class SliderSpin : public QWidget {
  Q_OBJECT
public:
  explicit SliderSpin(int minimum = 1, int maximum = 100, QWidget* parent = nullptr);
  //! Keeps the slider at most `width` pixels wide (for toolbars).
  void setSliderWidth(int width);
  int value() const;
  //! Shows `value` without reporting a change.
  void setValue(int value);
  QSlider* slider() const { return slider_; }
  QSpinBox* spinBox() const { return spin_; }

signals:
  //! The user changed the value (slider or spin box).
  void valueChanged(int value);
  //! The user let go of the slider or left the spin box: the end of one edit.
  void editingFinished();

private:
  QSlider* slider_;
  QSpinBox* spin_;
};

//! A button showing a colour; clicking it opens a QColorDialog.
class ColorButton : public QPushButton {
  Q_OBJECT
public:
  explicit ColorButton(QWidget* parent = nullptr);
  tuft::Color color() const { return color_; }
  //! Shows `color` without reporting a change.
  void setColor(const tuft::Color& color);

signals:
  //! The user picked a colour.
  void colorChosen(const tuft::Color& color);

private:
  tuft::Color color_;
};

//! Parameters of the tufts the draw tool makes and the projection plane's snap buttons, in
//! one row for the draw tool's toolbar.
class DefaultsPanel : public QWidget {
  Q_OBJECT
public:
  explicit DefaultsPanel(QWidget* parent = nullptr);
  int d() const;
  int p() const;
  tuft::Color color() const;
  SliderSpin* dControl() const { return d_; }
  SliderSpin* pControl() const { return p_; }

signals:
  void changed();
  //! Snap buttons of the projection plane: 0 camera, 1 x, 2 y, 3 z.
  void snapRequested(int axis);

private:
  SliderSpin* d_;
  SliderSpin* p_;
  ColorButton* color_;
};

//! The selected tuft: name, d, p, profile and its curve, colour, and its style
//! (cross-section, flatness, twist, curl; docs/styles.md).
class TuftPanel : public QGroupBox {
  Q_OBJECT
public:
  explicit TuftPanel(QWidget* parent = nullptr);
  //! Shows a tuft (null: none); generated tufts are shown read-only with `note`.
  void setTuft(const tuft::Tuft* tuft, bool editable, const QString& note = {});
  SliderSpin* dControl() const { return d_; }
  SliderSpin* pControl() const { return p_; }
  QLineEdit* nameEdit() const { return name_; }
  QComboBox* profileBox() const { return profile_; }
  ColorButton* colorButton() const { return color_; }
  //! The profile curve's values, one row each: column 0 the position s_i, column 1 a spin
  //! box with the value.
  QTableWidget* profileCurveTable() const { return curveTable_; }
  //! The spin box of profile curve value `row` (null when there is no such row).
  QDoubleSpinBox* profileCurveValueBox(int row) const;
  QPushButton* addCurveValueButton() const { return addCurveValue_; }
  QPushButton* removeCurveValueButton() const { return removeCurveValue_; }
  QComboBox* shapeBox() const { return shape_; }
  QDoubleSpinBox* flatnessBox() const { return flatness_; }
  QDoubleSpinBox* twistBox() const { return twist_; }
  QComboBox* curlKindBox() const { return curlKind_; }
  QDoubleSpinBox* curlAmplitudeBox() const { return curlAmplitude_; }
  QDoubleSpinBox* curlTurnsBox() const { return curlTurns_; }
  QDoubleSpinBox* curlStartBox() const { return curlStart_; }
  //! "Keep outside the head" and its margin (world units, cm on the bundled heads).
  QCheckBox* keepOutsideBox() const { return keepOutside_; }
  QDoubleSpinBox* outsideMarginBox() const { return outsideMargin_; }

signals:
  void nameEdited(const QString& name);
  void dChanged(int d);
  void pChanged(int p);
  void profileChanged(tuft::ProfileShape profile);
  //! A value of the profile curve was edited, or one was added or removed (`resized`).
  void profileCurveChanged(const std::vector<double>& values, bool resized);
  void colorChosen(const tuft::Color& color);
  void shapeChanged(tuft::CrossSectionShape shape);
  void flatnessChanged(double flatness);
  void twistChanged(double degrees);
  void curlKindChanged(tuft::CurlKind kind);
  void curlAmplitudeChanged(double amplitude);
  void curlTurnsChanged(double turns);
  void curlStartChanged(double start);
  //! Keep outside ticked or unticked (`margin` unset: off), or its margin edited (`spin`).
  void keepOutsideChanged(const std::optional<double>& margin, bool spin);
  //! One edit ended (slider released, spin box left): the next change is a new undo step.
  void editingFinished();

private:
  //! Shows `values` in the curve table, rebuilding its rows only when their number changes
  //! (so that the spin box being edited keeps the focus).
  void showProfileCurve(const std::vector<double>& values);
  //! Enables the controls that apply to the shown profile, shape and curl.
  void updateEnabled();

  QLabel* info_;
  QLineEdit* name_;
  SliderSpin* d_;
  SliderSpin* p_;
  QComboBox* profile_;
  QWidget* curveEditor_; // the table and its buttons, shown for the Curve profile
  QTableWidget* curveTable_;
  QPushButton* addCurveValue_;
  QPushButton* removeCurveValue_;
  ColorButton* color_;
  QComboBox* shape_;
  QDoubleSpinBox* flatness_;
  QDoubleSpinBox* twist_;
  QComboBox* curlKind_;
  QDoubleSpinBox* curlAmplitude_;
  QDoubleSpinBox* curlTurns_;
  QDoubleSpinBox* curlStart_;
  QCheckBox* keepOutside_;
  QDoubleSpinBox* outsideMargin_;
  //! The shown tuft's profile curve, exactly: the boxes round to their decimals, and an edit
  //! of one value must not round the others.
  std::vector<double> curve_;
  bool editable_ = false;
};

//! The fill generator: start and end tuft, densities, random placement, bake.
class FillPanel : public QGroupBox {
  Q_OBJECT
public:
  explicit FillPanel(QWidget* parent = nullptr);
  //! The user tufts to choose from: id and label.
  void setTuftChoices(const std::vector<std::pair<std::int32_t, QString>>& choices);
  //! Shows a fill (null: the values for a new one) and what it made.
  void setFill(const tuft::Fill* fill, const QString& summary = {});
  //! Preselects start and end for a new fill.
  void setEnds(std::int32_t start, std::int32_t end);
  //! The fill as the panel shows it (id 0).
  tuft::Fill values() const;

  QComboBox* startBox() const { return start_; }
  QComboBox* endBox() const { return end_; }
  SliderSpin* mWControl() const { return mW_; }
  SliderSpin* mUControl() const { return mU_; }
  SliderSpin* mDControl() const { return mD_; }
  QCheckBox* randomBox() const { return random_; }
  QSpinBox* seedBox() const { return seed_; }
  QCheckBox* resampleBox() const { return resample_; }
  QCheckBox* followScalpBox() const { return followScalp_; }
  //! "Keep outside the head" and its margin, for the selected fill's tufts (enabled with a
  //! fill selected; without one they show what New fill gives).
  QCheckBox* keepOutsideBox() const { return keepOutside_; }
  QDoubleSpinBox* outsideMarginBox() const { return outsideMargin_; }
  //! Which way round the head from Start to End (tuft::FillDirection, as the items' data).
  QComboBox* directionBox() const { return direction_; }
  //! What the view's preview of the chosen span says: the tufts it makes, a face crossing, a
  //! refusal, a Start and End that are the same tuft.
  QLabel* noteLabel() const { return note_; }
  //! Offered while the selected fill's Start and End have just been made the same tuft: makes
  //! the fill go once around the head (never made without it: a pick on the way to other ends
  //! must not make a full circle).
  QPushButton* fullCircleButton() const { return fullCircle_; }
  //! Shows `text` under the choices (empty hides it), in the warning colour when `warning`.
  void setNote(const QString& text, bool warning);
  //! Shows or hides fullCircleButton().
  void offerFullCircle(bool offer);
  QPushButton* createButton() const { return create_; }
  QPushButton* deleteButton() const { return delete_; }
  QPushButton* bakeButton() const { return bake_; }

signals:
  //! A value changed (for the selected fill: an edit). `control` names the slider or spin box
  //! whose steps these are ("mW", "mU", "mD", "seed", "outsideMargin"); empty for a tick or a
  //! choice.
  void edited(const QString& control);
  void editingFinished();
  //! The user chose a Start, End or Direction (after the edited() it makes).
  void endsChosen();
  //! The user pressed fullCircleButton().
  void fullCircleConfirmed();
  void createRequested();
  void deleteRequested();
  void bakeRequested();

private:
  void selectId(QComboBox* box, std::int32_t id);

  QLabel* info_;
  QComboBox* start_;
  QComboBox* end_;
  SliderSpin* mW_;
  SliderSpin* mU_;
  SliderSpin* mD_;
  QCheckBox* random_;
  QSpinBox* seed_;
  QCheckBox* resample_;
  QCheckBox* followScalp_;
  QCheckBox* keepOutside_;
  QDoubleSpinBox* outsideMargin_;
  QComboBox* direction_;
  QLabel* note_;
  QPushButton* fullCircle_;
  QPushButton* create_;
  QPushButton* delete_;
  QPushButton* bake_;
  std::vector<std::pair<std::int32_t, QString>> choices_;
  bool hasFill_ = false;
  bool noteWarning_ = false;
};

//! Keeps the mouse wheel for scrolling over `area` (the property panels): its combo boxes, spin
//! boxes and sliders take wheel steps only while they have the keyboard focus (given by a click
//! or Tab, never by the wheel), so that scrolling the panels never changes a value it passes
//! over. Applies to controls added to `area` later too.
void keepWheelForScrolling(QWidget* area);

} // namespace tuft::modeler
