//! \file mainwindow.cpp
//! The main window: its parts, the docks, and the panels and list kept in step with the
//! document and the selection. The actions and menus are in mainwindow_menus.cpp, the edits of
//! the selection in mainwindow_edits.cpp, files and recovery in mainwindow_files.cpp.

#include "mainwindow.h"

#include "document.h"
#include "fillpreview.h"
#include "hairview.h"
#include "panels.h"
#include "recovery.h"
#include "swing.h"
#include "transform_panel.h"
#include "tufttree.h"

#include "tuft/error.h"
#include "tuft/groups.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLabel>
#include <QMessageBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cstdio>

namespace tuft::modeler {

namespace {

constexpr int kAutosaveIntervalMs = 30000;
// Written this long after the last change of a burst (a drag, a run of slider steps).
constexpr int kBurstDelayMs = 2000;

} // namespace

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options), document_(new Document(this)),
      view_(new HairView(this)), tools_(new ToolController(document_, view_, this)),
      tree_(new TuftTree), defaultsPanel_(new DefaultsPanel), tuftPanel_(new TuftPanel),
      fillPanel_(new FillPanel), statusLabel_(new QLabel), countLabel_(new QLabel) {
  setObjectName("mainWindow");
  setCentralWidget(view_);
  view_->setHair(document_->hairPolyData());
  fillPreview_ = std::make_unique<FillPreview>(view_->renderer());
  buildActions();
  buildMenus();
  buildSymmetry();
  buildPresets();
  buildDocks();
  buildGroups();
  buildSwing();
  buildReferences();
  statusBar()->addWidget(statusLabel_, 1);
  statusBar()->addPermanentWidget(countLabel_);
  // A message (what was just done, an error) stays a few seconds; then the status bar says
  // again what the current tool and selection expect, so that it never keeps a stale line.
  statusTimer_ = new QTimer(this);
  statusTimer_->setSingleShot(true);
  connect(statusTimer_, &QTimer::timeout, this, [this] { statusLabel_->setText(stateText()); });
  connectDocument();
  resize(1280, 800);
  // The spin boxes' undo keys (eventFilter): shortcuts are looked up before the focus widget
  // sees the key, so the filter sits on the application.
  qApp->installEventFilter(this);

  if (options_.autosave) {
    recovery_ = std::make_unique<Recovery>(options_.recoveryFolder);
    autosaveTimer_ = new QTimer(this);
    autosaveTimer_->setInterval(kAutosaveIntervalMs);
    connect(autosaveTimer_, &QTimer::timeout, this, &MainWindow::writeRecovery);
    autosaveTimer_->start();
    burstTimer_ = new QTimer(this);
    burstTimer_->setSingleShot(true);
    burstTimer_->setInterval(kBurstDelayMs);
    connect(burstTimer_, &QTimer::timeout, this, &MainWindow::writeRecovery);
  }

  tools_->setDefaults(defaultsPanel_->d(), defaultsPanel_->p(), defaultsPanel_->color());
  updateRecentMenu();
  updateTitle();
  statusLabel_->setText(stateText());
}

MainWindow::~MainWindow() {
  qApp->removeEventFilter(this);
  // A clean exit leaves no recovery file behind.
  if (recovery_) recovery_->discard();
  // The document and the tools go with the window's children, after the window's own parts:
  // none of their last signals may reach it.
  disconnect(document_, nullptr, this, nullptr);
  disconnect(document_->undoStack(), nullptr, this, nullptr);
  disconnect(tools_, nullptr, this, nullptr);
  disconnect(document_->undoStack(), nullptr, nullptr, nullptr);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::ShortcutOverride) return QMainWindow::eventFilter(watched, event);
  auto* spinBox = qobject_cast<QAbstractSpinBox*>(watched);
  if (!spinBox && watched->parent())
    spinBox = qobject_cast<QAbstractSpinBox*>(watched->parent()); // its line edit
  if (!spinBox || spinBox->window() != this) return QMainWindow::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  const QKeySequence pressed(static_cast<int>(key->modifiers()) | key->key());
  bool undoOrRedo = false;
  for (const char* name : {"undo", "redo"})
    for (const QKeySequence& shortcut : action(name)->shortcuts())
      undoOrRedo = undoOrRedo || shortcut.matches(pressed) == QKeySequence::ExactMatch;
  if (!undoOrRedo) return QMainWindow::eventFilter(watched, event);
  // The value typed so far is an edit of its own (the panel reports it), and the arrow steps
  // of this box merge no further: the undo takes back whole steps.
  spinBox->interpretText();
  ++editSession_;
  // Not accepted: the shortcut goes to the window's undo or redo action.
  event->ignore();
  return true;
}

QAction* MainWindow::action(const QString& name) const {
  for (QAction* a : actions_)
    if (a->objectName() == name) return a;
  return nullptr;
}

QString MainWindow::statusText() const {
  return statusLabel_->text();
}

QString MainWindow::stateText() const {
  if (swing_ && swing_->running())
    return tr("Swing: the head rocks and the hair follows. Drag to turn the camera; press W to "
              "stop and edit again");
  if (tools_->tool() == Tool::Draw) {
    const std::size_t points = tools_->draftPoints().size();
    if (points == 0) return tr("Draw: click on the head to place the root of a new tuft");
    if (points == 1)
      return tr("Draw: click on the plane to add the next point (X, Y, Z or C turns the plane; "
                "Backspace removes the root, Esc cancels)");
    return tr("Draw: %1 points. Click to add more; Enter or double-click finishes, Backspace "
              "removes the last point, Esc cancels")
        .arg(points);
  }
  const Selection& s = tools_->selection();
  if (tools_->selectedTufts().size() > 1)
    return tr("%1 tufts selected: panel edits, Transform, Delete, Duplicate and Group apply to "
              "all; Esc clears")
        .arg(tools_->selectedTufts().size());
  if (s.kind == Selection::Kind::Tuft) {
    if (const auto fill = document_->generatingFill(s.id))
      return tr("Tuft %1, generated by fill %2: edit the fill or bake it; Esc clears the "
                "selection")
          .arg(s.id)
          .arg(*fill);
    return tr("Tuft %1 selected: drag its handles to shape it; Esc clears the selection").arg(s.id);
  }
  if (s.kind == Selection::Kind::Fill)
    return tr("Fill %1 selected: change it in the fill panel; Esc clears the selection").arg(s.id);
  if (document_->project().tufts.empty())
    return tr("No tufts yet: press D, then click on the head to draw the first one");
  return tr("Select: click a tuft to select it; press D to draw a new one");
}

void MainWindow::showStatus(const QString& message) {
  if (message.isEmpty()) {
    statusTimer_->stop();
    statusLabel_->setText(stateText());
    return;
  }
  statusLabel_->setText(message);
  statusTimer_->start(options_.statusMessageMs);
}

void MainWindow::showState() {
  // A message still showing keeps its few seconds (a drag's "Moving the root" through the
  // changes the drag makes); the timer brings the state back after it.
  if (!statusTimer_->isActive()) statusLabel_->setText(stateText());
}

void MainWindow::buildDocks() {
  auto* left = new QDockWidget(tr("Tufts and fills"), this);
  left->setObjectName("tuftDock");
  left->setWidget(tree_);
  left->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, left);
  connect(tree_, &TuftTree::selected, tools_, &ToolController::select);
  connect(tree_, &TuftTree::selectedTufts, tools_, &ToolController::selectTufts);

  transformPanel_ = new TransformPanel;
  connect(transformPanel_, &TransformPanel::applyRequested, this,
          [this](const SelectionTransform& transform) { transformSelection(transform); });
  auto* panels = new QWidget;
  auto* column = new QVBoxLayout(panels);
  column->addWidget(tuftPanel_);
  column->addWidget(transformPanel_);
  column->addWidget(fillPanel_);
  column->addStretch(1);
  auto* scroll = new QScrollArea;
  propertyScroll_ = scroll;
  scroll->setWidget(panels);
  keepWheelForScrolling(panels);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // As wide as the panels want, with room for the vertical scroll bar.
  scroll->setMinimumWidth(panels->sizeHint().width() +
                          scroll->verticalScrollBar()->sizeHint().width() + 2);
  auto* right = new QDockWidget(tr("Properties"), this);
  right->setObjectName("propertyDock");
  right->setWidget(scroll);
  right->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::RightDockWidgetArea, right);
  resizeDocks({left}, {300}, Qt::Horizontal);

  connect(defaultsPanel_, &DefaultsPanel::changed, this, [this] {
    tools_->setDefaults(defaultsPanel_->d(), defaultsPanel_->p(), defaultsPanel_->color());
  });
  connect(defaultsPanel_, &DefaultsPanel::snapRequested, this, [this](int axis) {
    tools_->snapPlane(static_cast<PlaneSnap>(axis));
    view_->setFocus();
  });

  connect(tuftPanel_, &TuftPanel::dChanged, this,
          [this](int d) { editSelectedTuft(tr("Change d"), "d", [d](Tuft& t) { t.d = d; }); });
  connect(tuftPanel_, &TuftPanel::pChanged, this,
          [this](int p) { editSelectedTuft(tr("Change p"), "p", [p](Tuft& t) { t.p = p; }); });
  connect(tuftPanel_, &TuftPanel::profileChanged, this, [this](ProfileShape profile) {
    editSelectedTuft(tr("Change profile"), "", [profile](Tuft& t) { setProfileShape(t, profile); });
  });
  connect(tuftPanel_, &TuftPanel::profileCurveChanged, this,
          [this](const std::vector<double>& values, bool resized) {
            editSelectedTuft(resized ? tr("Change profile curve values") : tr("Edit profile curve"),
                             resized ? QString() : QString("profileCurve"),
                             [&values](Tuft& t) { t.profileCurve = values; });
          });
  connect(tuftPanel_, &TuftPanel::shapeChanged, this, [this](CrossSectionShape shape) {
    editSelectedTuft(tr("Change cross-section"), "", [shape](Tuft& t) { t.style.shape = shape; });
  });
  connect(tuftPanel_, &TuftPanel::flatnessChanged, this, [this](double flatness) {
    editSelectedTuft(tr("Change flatness"), "flatness",
                     [flatness](Tuft& t) { t.style.flatness = flatness; });
  });
  connect(tuftPanel_, &TuftPanel::twistChanged, this, [this](double twist) {
    editSelectedTuft(tr("Change twist"), "twist", [twist](Tuft& t) { t.style.twist = twist; });
  });
  connect(tuftPanel_, &TuftPanel::curlKindChanged, this, [this](CurlKind kind) {
    editSelectedTuft(tr("Change curl"), "", [kind](Tuft& t) { t.style.curl.kind = kind; });
  });
  connect(tuftPanel_, &TuftPanel::curlAmplitudeChanged, this, [this](double amplitude) {
    editSelectedTuft(tr("Change curl amplitude"), "curlAmplitude",
                     [amplitude](Tuft& t) { t.style.curl.amplitude = amplitude; });
  });
  connect(tuftPanel_, &TuftPanel::curlTurnsChanged, this, [this](double turns) {
    editSelectedTuft(tr("Change curl turns"), "curlTurns",
                     [turns](Tuft& t) { t.style.curl.turns = turns; });
  });
  connect(tuftPanel_, &TuftPanel::curlStartChanged, this, [this](double start) {
    editSelectedTuft(tr("Change curl start"), "curlStart",
                     [start](Tuft& t) { t.style.curl.start = start; });
  });
  connect(tuftPanel_, &TuftPanel::keepOutsideChanged, this,
          [this](const std::optional<double>& margin, bool spin) {
            editSelectedTuft(spin ? tr("Change keep outside margin") : tr("Change keep outside"),
                             spin ? QString("outsideMargin") : QString(),
                             [&margin](Tuft& t) { t.keepOutside = margin; });
          });
  connect(tuftPanel_, &TuftPanel::colorChosen, this, [this](const Color& color) {
    editSelectedTuft(tr("Change colour"), "", [color](Tuft& t) { t.color = color; });
  });
  connect(tuftPanel_, &TuftPanel::nameEdited, this, [this](const QString& name) {
    editSelectedTuft(
        tr("Rename tuft"), "", [name](Tuft& t) { t.name = name.toStdString(); }, false);
  });
  connect(tuftPanel_, &TuftPanel::editingFinished, this, [this] { ++editSession_; });

  connect(fillPanel_, &FillPanel::edited, this, &MainWindow::editSelectedFill);
  connect(fillPanel_, &FillPanel::edited, this, [this] {
    if (choosingFill_) updateFillPreview();
  });
  connect(fillPanel_, &FillPanel::endsChosen, this, [this] {
    choosingFill_ = true;
    updateFillPreview();
  });
  connect(fillPanel_, &FillPanel::fullCircleConfirmed, this, &MainWindow::confirmFullCircle);
  connect(fillPanel_, &FillPanel::editingFinished, this, [this] { ++editSession_; });
  connect(fillPanel_, &FillPanel::createRequested, this,
          [this] { createFill(fillPanel_->values()); });
  connect(fillPanel_, &FillPanel::deleteRequested, this, [this] {
    const std::int32_t id = selectedFillId();
    if (id == 0) return;
    tools_->select({Selection::Kind::Fill, id});
    deleteSelection();
  });
  connect(fillPanel_, &FillPanel::bakeRequested, this, [this] { bakeSelectedFill(); });
}

void MainWindow::connectDocument() {
  connect(document_, &Document::projectChanged, this, &MainWindow::projectChanged);
  connect(document_, &Document::headChanged, this,
          [this] { view_->setHead(document_->head().polyData); });
  connect(document_, &Document::pathChanged, this, [this] {
    updateTitle();
    if (!document_->path().isEmpty()) addRecent(document_->path());
  });
  connect(document_, &Document::failed, this,
          [this](const QString& message) { reportError(tr("Undo"), message); });
  connect(document_->undoStack(), &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
  connect(tools_, &ToolController::status, this, &MainWindow::showStatus);
  connect(tools_, &ToolController::selectionChanged, this, &MainWindow::selectionChanged);
  connect(tools_, &ToolController::failed, this,
          [this](const QString& message) { reportError(tr("Edit"), message); });
  connect(tools_, &ToolController::toolChanged, this, [this](Tool tool) {
    action(tool == Tool::Draw ? "draw" : "select")->setChecked(true);
    showStatus({});
  });
  connect(view_, &HairView::firstFrame, this, [this] {
    if (options_.timing)
      std::fprintf(stderr, "tuft-modeler: first frame after %lld ms\n",
                   static_cast<long long>(view_->firstFrameTime()));
  });
}

void MainWindow::projectChanged() {
  QElapsedTimer clock;
  clock.start();
  // The tufts of hidden groups are left out of the view (a change of them makes the view's
  // copy anew, which takes the hair's change too).
  if (!view_->setHiddenTufts(hiddenTufts(document_->project(), document_->hairstyle())))
    view_->hairChanged();
  tools_->refresh();
  swingProjectChanged();
  if (tree_->rebuild(*document_))
    tree_->showSelection(tools_->selection(), tools_->selectedTufts());
  updatePanels();
  updateFillPreview();
  updateCounts();
  updateTitle();
  showState();
  const qint64 widgets = clock.elapsed();
  // With --timing the frame is drawn at once, to be measured; otherwise once control is
  // back in the event loop (with whatever else the edit changed).
  qint64 frame = -1;
  if (options_.timing) {
    view_->render();
    frame = clock.elapsed() - widgets;
  } else {
    view_->scheduleRender();
  }
  if (recovery_) {
    recoveryDirty_ = true;
    burstTimer_->start();
  }
  if (options_.timing) {
    const RebuildTiming& t = document_->lastTiming();
    std::fprintf(stderr,
                 "tuft-modeler: rebuild: fills %.2f ms, sweep %.2f ms (%d swept, %d cached), "
                 "merge %.2f ms, polydata %.2f ms; panels %lld ms; render %lld ms\n",
                 t.expand, t.sweep, t.swept, t.reused, t.merge, t.convert,
                 static_cast<long long>(widgets), static_cast<long long>(frame));
  }
}

void MainWindow::selectionChanged() {
  tree_->showSelection(tools_->selection(), tools_->selectedTufts());
  updatePanels();
  // Another selection ends the choice of a fill's ends (a new fill selects itself).
  choosingFill_ = false;
  updateFillPreview();
  showState();
  // The panel of what was selected comes into view: in a window too short for both panels
  // (1280 x 800) the fill panel lies below the tuft panel.
  const Selection& s = tools_->selection();
  const bool fill = s.kind == Selection::Kind::Fill ||
                    (s.kind == Selection::Kind::Tuft && document_->generatingFill(s.id));
  if (fill)
    propertyScroll_->ensureWidgetVisible(fillPanel_, 0, 0);
  else if (s.kind == Selection::Kind::Tuft)
    propertyScroll_->ensureWidgetVisible(tuftPanel_, 0, 0);
}

std::int32_t MainWindow::selectedFillId() const {
  const Selection& s = tools_->selection();
  if (s.kind == Selection::Kind::Fill) return s.id;
  if (s.kind == Selection::Kind::Tuft) {
    if (const auto fill = document_->generatingFill(s.id)) return *fill;
  }
  return 0;
}

void MainWindow::updatePanels() {
  const Project& project = document_->project();
  const Selection& s = tools_->selection();

  std::vector<std::pair<std::int32_t, QString>> choices;
  for (const Tuft& t : project.tufts)
    choices.emplace_back(t.id, tr("%1 - %2 pts").arg(tuftLabel(t)).arg(t.points.size()));
  fillPanel_->setTuftChoices(choices);

  const std::vector<std::int32_t>& selected = tools_->selectedTufts();
  int locked = 0;
  for (const std::int32_t id : selected) locked += isTuftLocked(project, id) ? 1 : 0;
  if (s.kind == Selection::Kind::Tuft) {
    const Tuft* tuft = document_->findTuft(s.id);
    const auto fill = document_->generatingFill(s.id);
    QString note;
    if (fill)
      note = tr("Generated by fill %1: edit the fill or bake it").arg(*fill);
    else if (locked)
      note = selected.size() > 1
                 ? tr("%1 of the %2 selected tufts are in locked groups: unlock "
                      "them to edit")
                       .arg(locked)
                       .arg(selected.size())
                 : tr("In the locked group %1: unlock it to edit the tuft")
                       .arg(QString::fromStdString(groupLabel(*groupOf(project, s.id))));
    else if (selected.size() > 1)
      note = tr("%1 tufts selected: showing tuft %2; a change here applies to all of them")
                 .arg(selected.size())
                 .arg(s.id);
    tuftPanel_->setTuft(tuft, !fill && !locked, note);
  } else {
    tuftPanel_->setTuft(nullptr, false);
  }
  transformPanel_->setTargets(
      locked ? 0 : static_cast<int>(selected.size()),
      locked ? tr("The selection has tufts in locked groups: unlock them to transform")
             : QString());

  const std::int32_t fillId = selectedFillId();
  const Fill* fill = fillId ? project.findFill(fillId) : nullptr;
  if (fill) {
    QString summary;
    for (const FillSummary& f : document_->hairstyle().fills) {
      if (f.fillId != fill->id) continue;
      summary = tr("%1 around, %2 towards the crown, %3 towards the neck")
                    .arg(f.around)
                    .arg(f.crown)
                    .arg(f.neck);
    }
    fillPanel_->setFill(fill, summary);
  } else {
    fillPanel_->setFill(nullptr);
    // Two selected user tufts are the natural ends of a new fill, one its start.
    if (selected.size() == 2) {
      fillPanel_->setEnds(selected[0], selected[1]);
    } else if (s.kind == Selection::Kind::Tuft && project.findTuft(s.id)) {
      const Fill values = fillPanel_->values();
      fillPanel_->setEnds(s.id, values.end);
    }
  }
}

void MainWindow::updateTitle() {
  QString name = document_->path().isEmpty() ? QString::fromStdString(document_->project().name)
                                             : QFileInfo(document_->path()).fileName();
  if (name.isEmpty()) name = tr("Untitled");
  setWindowTitle(tr("%1[*] - Tuft Modeler").arg(name));
  setWindowModified(document_->isModified());
}

void MainWindow::updateCounts() {
  const std::size_t user = document_->project().tufts.size();
  const std::size_t all = document_->hairstyle().tufts.size();
  countLabel_->setText(tr("%1 tufts (%2 drawn, %3 generated), %4 triangles")
                           .arg(all)
                           .arg(user)
                           .arg(all - user)
                           .arg(document_->mesh().triangleCount()));
}

void MainWindow::reportError(const QString& title, const QString& message) {
  lastError_ = message;
  showStatus(message);
  if (options_.interactive) QMessageBox::warning(this, title, message);
}

} // namespace tuft::modeler
