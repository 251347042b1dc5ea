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

#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QSlider;
class QSpinBox;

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

//! The selected tuft: name, d, p, profile, colour.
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

signals:
  void nameEdited(const QString& name);
  void dChanged(int d);
  void pChanged(int p);
  void profileChanged(tuft::ProfileShape profile);
  void colorChosen(const tuft::Color& color);
  //! One edit ended (slider released, spin box left): the next change is a new undo step.
  void editingFinished();

private:
  QLabel* info_;
  QLineEdit* name_;
  SliderSpin* d_;
  SliderSpin* p_;
  QComboBox* profile_;
  ColorButton* color_;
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
  QPushButton* createButton() const { return create_; }
  QPushButton* deleteButton() const { return delete_; }
  QPushButton* bakeButton() const { return bake_; }

signals:
  //! A value changed (for the selected fill: an edit).
  void edited();
  void editingFinished();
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
  QPushButton* create_;
  QPushButton* delete_;
  QPushButton* bake_;
  std::vector<std::pair<std::int32_t, QString>> choices_;
  bool hasFill_ = false;
};

} // namespace tuft::modeler
