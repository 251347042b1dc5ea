//! \file mainwindow_swing.cpp
//! The main window's Swing preview (swing.h, docs/modeler.md "Swing"): the toggle, its dock,
//! editing switched off while it runs, and the spring parameter edits, each one undo step
//! through tuft::editSpringSettings.

#include "mainwindow.h"

#include "document.h"
#include "hairview.h"
#include "panels.h"
#include "swing.h"
#include "swing_panel.h"
#include "tufttree.h"

#include "tuft/edits.h"
#include "tuft/error.h"

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QTimer>
#include <QToolBar>

namespace tuft::modeler {

namespace {

// The actions that edit the project or start an edit: off while Swing runs, since the view
// shows the posed hair, not the one they would edit. Undo and redo stay (their stack keeps
// them enabled): the preview follows what they do (SwingPreview::documentChanged).
constexpr const char* kEditingActions[] = {"select",      "draw",        "delete",     "duplicate",
                                           "mirror",      "new-fill",    "bake-fill",  "bake-all",
                                           "import-head", "select-none", "unlink-twin"};

// How often the dock's note (time, frame cost) is written while Swing runs.
constexpr int kNoteIntervalMs = 500;

} // namespace

void MainWindow::buildSwing() {
  swing_ = new SwingPreview(document_, view_, this);
  swingPanel_ = new SwingPanel(action("swing"));
  swingDock_ = new QDockWidget(tr("Swing"), this);
  swingDock_->setObjectName("swingDock");
  swingDock_->setWidget(swingPanel_);
  swingDock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                          QDockWidget::DockWidgetClosable);
  // A tab beside the Properties (which are off while Swing runs), so that neither is squeezed:
  // brought to the front when Swing starts, the Properties again when it stops. Shown when
  // Swing is first turned on, and from View > Swing Panel.
  addDockWidget(Qt::RightDockWidgetArea, swingDock_);
  if (auto* properties = findChild<QDockWidget*>("propertyDock"))
    tabifyDockWidget(properties, swingDock_);
  swingDock_->hide();
  // Its menu item beside the toggle, for a dock closed by its button.
  for (QWidget* widget : action("swing")->associatedWidgets())
    if (auto* menu = qobject_cast<QMenu*>(widget)) {
      QAction* show = swingDock_->toggleViewAction();
      show->setText(tr("Swing &Panel"));
      show->setObjectName("swing-panel");
      menu->addAction(show);
    }
  swingPanel_->setSpring(document_->project().settings.spring.value_or(SpringSettings{}));

  connect(swingPanel_, &SwingPanel::rockChanged, this,
          [this](double amplitude, double period) { swing_->setRock(amplitude, period); });
  connect(swingPanel_, &SwingPanel::springEdited, this,
          [this](const QString& field, double value) { editSpring(field, value); });
  connect(swingPanel_, &SwingPanel::editingFinished, this, [this] { ++editSession_; });

  swingNoteTimer_ = new QTimer(this);
  swingNoteTimer_->setInterval(kNoteIntervalMs);
  connect(swingNoteTimer_, &QTimer::timeout, this, &MainWindow::updateSwingNote);
  updateSwingNote();
}

bool MainWindow::setSwing(bool on) {
  if (on == swing_->running()) return true;
  QAction* toggle = action("swing");
  if (on) {
    // A tuft being drawn is cancelled: the preview shows the hair as it is.
    tools_->setTool(Tool::Select);
    try {
      swing_->start();
    } catch (const tuft::Error& e) {
      const QSignalBlocker blocker(toggle);
      toggle->setChecked(false);
      reportError(tr("Swing"), QString::fromStdString(e.what()));
      return false;
    }
    swingDock_->show();
    swingDock_->raise();
    swingNoteTimer_->start();
  } else {
    swing_->stop();
    swingNoteTimer_->stop();
    if (auto* properties = findChild<QDockWidget*>("propertyDock")) properties->raise();
  }
  {
    const QSignalBlocker blocker(toggle);
    toggle->setChecked(on);
  }
  // Editing is off while the hair is posed: the view's input goes to the camera alone.
  view_->setInput(on ? nullptr : tools_);
  for (const char* name : kEditingActions) action(name)->setEnabled(!on);
  tree_->setEnabled(!on);
  propertyScroll_->setEnabled(!on);
  defaultsPanel_->setEnabled(!on);
  if (!on) tools_->refresh(); // the selection's outline and handles again
  updateSwingNote();
  showStatus({});
  view_->scheduleRender();
  return true;
}

void MainWindow::editSpring(const QString& field, double value) {
  // The steps of one spin box edit (its arrows held, say) are one undo step.
  const QString key = QString("spring:%1:%2").arg(field).arg(editSession_);
  const QString text = field == "stiffness"      ? tr("Change stiffness")
                       : field == "gravityPower" ? tr("Change gravity power")
                                                 : tr("Change drag");
  applyChange(
      text,
      [&] {
        return editSpringSettings(document_->project(), [&](SpringSettings& s) {
          if (field == "stiffness")
            s.stiffness = value;
          else if (field == "gravityPower")
            s.gravityPower = value;
          else
            s.dragForce = value;
        });
      },
      key);
  // A refused value: the panel shows the document's again.
  swingPanel_->setSpring(document_->project().settings.spring.value_or(SpringSettings{}));
}

void MainWindow::swingProjectChanged() {
  swingPanel_->setSpring(document_->project().settings.spring.value_or(SpringSettings{}));
  if (!swing_->running()) return;
  try {
    swing_->documentChanged();
  } catch (const tuft::Error& e) {
    setSwing(false);
    reportError(tr("Swing"), QString::fromStdString(e.what()));
  }
}

void MainWindow::updateSwingNote() {
  if (!swing_->running()) {
    swingPanel_->setNote(tr("Swing rocks the head and lets the hair follow on its spring bones "
                            "(a rig with the defaults where the hairstyle has none). Nothing "
                            "of it is saved but the spring parameters."));
    return;
  }
  const SwingTiming& t = swing_->lastTiming();
  const std::size_t chains = swing_->simulation()->rig().chains.size();
  swingPanel_->setNote(chains == 0 ? tr("No tufts to swing yet: only the head rocks.")
                                   : tr("%1 chains, %2 s. A frame: simulation %3 ms, skinning "
                                        "%4 ms, upload %5 ms, drawing %6 ms")
                                         .arg(chains)
                                         .arg(swing_->time(), 0, 'f', 1)
                                         .arg(t.simulate, 0, 'f', 1)
                                         .arg(t.pose, 0, 'f', 1)
                                         .arg(t.upload, 0, 'f', 1)
                                         .arg(t.render, 0, 'f', 0));
}

} // namespace tuft::modeler
