#include "mainwindow.h"

#include "document.h"
#include "hairview.h"
#include "panels.h"
#include "progress.h"
#include "recovery.h"
#include "tufttree.h"

#include "tuft/edits.h"
#include "tuft/error.h"
#include "tuft/vtk/head_io.h"
#include "tuft/vtk/render.h"
#include "tuft/vtk/writers.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace tuft::modeler {

namespace {

constexpr int kAutosaveIntervalMs = 30000;
// Written this long after the last change of a burst (a drag, a run of slider steps).
constexpr int kBurstDelayMs = 2000;
constexpr int kMaxRecentFiles = 8;
constexpr const char* kRecentKey = "recentFiles";

QString formatFilter() {
  QStringList filters;
  for (const std::string& extension : vtk::hairFormats()) {
    const QString ext = QString::fromStdString(extension).mid(1);
    filters << QObject::tr("%1 files (*.%2)").arg(ext.toUpper(), ext);
  }
  return filters.join(";;");
}

} // namespace

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options), document_(new Document(this)),
      view_(new HairView(this)), tools_(new ToolController(document_, view_, this)),
      tree_(new TuftTree), defaultsPanel_(new DefaultsPanel), tuftPanel_(new TuftPanel),
      fillPanel_(new FillPanel), statusLabel_(new QLabel), countLabel_(new QLabel) {
  setObjectName("mainWindow");
  setCentralWidget(view_);
  view_->setHair(document_->hairPolyData());
  buildActions();
  buildMenus();
  buildDocks();
  statusBar()->addWidget(statusLabel_, 1);
  statusBar()->addPermanentWidget(countLabel_);
  connectDocument();
  resize(1280, 800);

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
  statusLabel_->setText(tr("Select: click a tuft to select it; press D to draw a new one"));
}

MainWindow::~MainWindow() {
  // A clean exit leaves no recovery file behind.
  if (recovery_) recovery_->discard();
  // The document and the tools go with the window's children, after the window's own parts:
  // none of their last signals may reach it.
  disconnect(document_, nullptr, this, nullptr);
  disconnect(document_->undoStack(), nullptr, this, nullptr);
  disconnect(tools_, nullptr, this, nullptr);
  disconnect(document_->undoStack(), nullptr, nullptr, nullptr);
}

QAction* MainWindow::action(const QString& name) const {
  for (QAction* a : actions_)
    if (a->objectName() == name) return a;
  return nullptr;
}

QString MainWindow::statusText() const {
  return statusLabel_->text();
}

void MainWindow::buildActions() {
  auto add = [this](const QString& name, const QString& text, const QKeySequence& key,
                    const std::function<void()>& run) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    if (!key.isEmpty()) a->setShortcut(key);
    if (run) connect(a, &QAction::triggered, this, [run] { run(); });
    actions_.push_back(a);
    return a;
  };
  add("new", tr("&New"), QKeySequence::New, [this] {
    if (maybeDiscard()) newProject();
  });
  add("open", tr("&Open..."), QKeySequence::Open, [this] { openDialog(); });
  add("save", tr("&Save"), QKeySequence::Save, [this] { save(); });
  add("save-as", tr("Save &As..."), QKeySequence("Ctrl+Shift+S"), [this] { saveAsDialog(); });
  add("import-head", tr("&Import Head..."), QKeySequence("Ctrl+I"), [this] { importHeadDialog(); });
  add("export-hair", tr("&Export Hair..."), QKeySequence("Ctrl+E"), [this] { exportDialog(); });
  add("screenshot", tr("Save Screens&hot..."), QKeySequence("Ctrl+Shift+P"),
      [this] { screenshotDialog(); });
  add("quit", tr("&Quit"), QKeySequence::Quit, [this] { close(); });

  QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setObjectName("undo");
  undo->setShortcut(QKeySequence("Ctrl+Z"));
  actions_.push_back(undo);
  QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setObjectName("redo");
  redo->setShortcuts({QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")});
  actions_.push_back(redo);
  add("delete", tr("&Delete"), QKeySequence::Delete, [this] { deleteSelection(); });
  add("duplicate", tr("D&uplicate"), QKeySequence("Ctrl+D"), [this] { duplicateSelection(); });
  add("mirror", tr("&Mirror"), QKeySequence("M"), [this] { mirrorSelection(); });
  add("select-none", tr("Select &None"), QKeySequence("Ctrl+Shift+A"),
      [this] { tools_->select({}); });

  auto* toolGroup = new QActionGroup(this);
  QAction* select = add("select", tr("&Select Tool"), QKeySequence("S"),
                        [this] { tools_->setTool(Tool::Select); });
  QAction* draw =
      add("draw", tr("&Draw Tool"), QKeySequence("D"), [this] { tools_->setTool(Tool::Draw); });
  for (QAction* a : {select, draw}) {
    a->setCheckable(true);
    toolGroup->addAction(a);
  }
  select->setChecked(true);
  select->setStatusTip(tr("Click a tuft to select it, drag its handles"));
  draw->setStatusTip(tr("Click the head for a root, then points on the plane"));
  add("new-fill", tr("New &Fill"), QKeySequence("F"), [this] { createFill(fillPanel_->values()); });
  add("bake-fill", tr("&Bake Fill"), QKeySequence(), [this] { bakeSelectedFill(); });
  add("bake-all", tr("Bake &All Fills"), QKeySequence(), [this] { bakeAllFills(); });

  const std::vector<std::pair<std::string, QString>> views = {
      {"front", tr("&Front")}, {"back", tr("&Back")}, {"left", tr("&Left")},
      {"right", tr("&Right")}, {"top", tr("&Top")},   {"three-quarter", tr("Three-&Quarter")}};
  for (std::size_t i = 0; i < views.size(); ++i) {
    const std::string name = views[i].first;
    add(QString::fromStdString("view-" + name), views[i].second,
        QKeySequence(QString::number(i + 1)), [this, name] {
          view_->setStandardView(name);
          view_->scheduleRender();
        });
  }
  add("reset-view", tr("&Reset View"), QKeySequence("Home"), [this] {
    view_->resetView();
    view_->scheduleRender();
  });
  auto toggle = [&](const QString& name, const QString& text, const QKeySequence& key, bool on,
                    const std::function<void(bool)>& set) {
    QAction* a = add(name, text, key, {});
    a->setCheckable(true);
    a->setChecked(on);
    connect(a, &QAction::toggled, this, [this, set](bool value) {
      set(value);
      view_->scheduleRender();
    });
    return a;
  };
  toggle("show-head", tr("Show &Head"), QKeySequence("H"), true,
         [this](bool on) { view_->setHeadVisible(on); });
  toggle("show-points", tr("Show &Control Points"), QKeySequence("P"), true,
         [this](bool on) { view_->setHandlesVisible(on); });
  toggle("show-plane", tr("Show Projection &Plane"), QKeySequence("L"), true,
         [this](bool on) { view_->setPlaneVisible(on); });
  toggle("toon", tr("&Toon Shading"), QKeySequence("T"), false,
         [this](bool on) { view_->setToon(on); });
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(action("new"));
  file->addAction(action("open"));
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(action("save"));
  file->addAction(action("save-as"));
  file->addSeparator();
  file->addAction(action("import-head"));
  file->addAction(action("export-hair"));
  file->addAction(action("screenshot"));
  file->addSeparator();
  file->addAction(action("quit"));

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(action("undo"));
  edit->addAction(action("redo"));
  edit->addSeparator();
  edit->addAction(action("delete"));
  edit->addAction(action("duplicate"));
  edit->addAction(action("mirror"));
  edit->addSeparator();
  edit->addAction(action("select-none"));

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  for (const char* name : {"view-front", "view-back", "view-left", "view-right", "view-top",
                           "view-three-quarter", "reset-view"})
    viewMenu->addAction(action(name));
  viewMenu->addSeparator();
  for (const char* name : {"show-head", "show-points", "show-plane", "toon"})
    viewMenu->addAction(action(name));

  QMenu* toolsMenu = menuBar()->addMenu(tr("&Tools"));
  toolsMenu->addAction(action("select"));
  toolsMenu->addAction(action("draw"));
  toolsMenu->addSeparator();
  toolsMenu->addAction(action("new-fill"));
  toolsMenu->addAction(action("bake-fill"));
  toolsMenu->addAction(action("bake-all"));

  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("toolbar");
  bar->setMovable(false);
  for (const char* name : {"select", "draw"}) bar->addAction(action(name));
  bar->addSeparator();
  bar->addAction(action("undo"));
  bar->addAction(action("redo"));
  bar->addSeparator();
  for (const char* name :
       {"view-front", "view-back", "view-left", "view-right", "view-top", "view-three-quarter"})
    bar->addAction(action(name));
  bar->addSeparator();
  bar->addAction(action("toon"));

  // The draw tool's settings on a row of their own.
  addToolBarBreak();
  QToolBar* drawBar = addToolBar(tr("Drawing"));
  drawBar->setObjectName("drawToolbar");
  drawBar->setMovable(false);
  drawBar->addWidget(defaultsPanel_);
}

void MainWindow::buildDocks() {
  auto* left = new QDockWidget(tr("Tufts and fills"), this);
  left->setObjectName("tuftDock");
  left->setWidget(tree_);
  left->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, left);
  connect(tree_, &TuftTree::selected, tools_, &ToolController::select);

  auto* panels = new QWidget;
  auto* column = new QVBoxLayout(panels);
  column->addWidget(tuftPanel_);
  column->addWidget(fillPanel_);
  column->addStretch(1);
  auto* scroll = new QScrollArea;
  scroll->setWidget(panels);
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
  connect(tuftPanel_, &TuftPanel::colorChosen, this, [this](const Color& color) {
    editSelectedTuft(tr("Change colour"), "", [color](Tuft& t) { t.color = color; });
  });
  connect(tuftPanel_, &TuftPanel::nameEdited, this, [this](const QString& name) {
    editSelectedTuft(tr("Rename tuft"), "", [name](Tuft& t) { t.name = name.toStdString(); });
  });
  connect(tuftPanel_, &TuftPanel::editingFinished, this, [this] { ++editSession_; });

  connect(fillPanel_, &FillPanel::edited, this, &MainWindow::editSelectedFill);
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
  connect(tools_, &ToolController::status, statusLabel_, &QLabel::setText);
  connect(tools_, &ToolController::selectionChanged, this, &MainWindow::selectionChanged);
  connect(tools_, &ToolController::failed, this,
          [this](const QString& message) { reportError(tr("Edit"), message); });
  connect(tools_, &ToolController::toolChanged, this,
          [this](Tool tool) { action(tool == Tool::Draw ? "draw" : "select")->setChecked(true); });
  connect(view_, &HairView::firstFrame, this, [this] {
    if (options_.timing)
      std::fprintf(stderr, "tuft-modeler: first frame after %lld ms\n",
                   static_cast<long long>(view_->firstFrameTime()));
  });
}

void MainWindow::projectChanged() {
  QElapsedTimer clock;
  clock.start();
  view_->hairChanged();
  tools_->refresh();
  if (tree_->rebuild(*document_)) tree_->showSelection(tools_->selection());
  updatePanels();
  updateCounts();
  updateTitle();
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
  tree_->showSelection(tools_->selection());
  updatePanels();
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

  if (s.kind == Selection::Kind::Tuft) {
    const Tuft* tuft = document_->findTuft(s.id);
    const auto fill = document_->generatingFill(s.id);
    tuftPanel_->setTuft(tuft, !fill,
                        fill ? tr("Generated by fill %1: edit the fill or bake it").arg(*fill)
                             : QString());
  } else {
    tuftPanel_->setTuft(nullptr, false);
  }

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
    // A selected user tuft is the natural start of a new fill.
    if (s.kind == Selection::Kind::Tuft && project.findTuft(s.id)) {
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
  statusBar()->showMessage(message, 10000);
  if (options_.interactive) QMessageBox::warning(this, title, message);
}

bool MainWindow::applyChange(const QString& text, const std::function<Project()>& edit,
                             const QString& mergeKey) {
  try {
    const Project after = edit();
    if (after == document_->project()) return true;
    document_->change(text, after, mergeKey);
    return true;
  } catch (const tuft::Error& e) {
    reportError(text, QString::fromStdString(e.what()));
    // The panels show the refused value: put the document's back.
    updatePanels();
    return false;
  }
}

void MainWindow::editSelectedTuft(const QString& text, const QString& property,
                                  const std::function<void(Tuft&)>& edit) {
  const Selection s = tools_->selection();
  if (s.kind != Selection::Kind::Tuft || !document_->project().findTuft(s.id)) return;
  // The steps of one slider drag (or one spin box edit) are one undo step.
  const QString key = property.isEmpty()
                          ? QString()
                          : QString("tuft:%1:%2:%3").arg(s.id).arg(property).arg(editSession_);
  applyChange(
      text, [&] { return editTuft(document_->project(), s.id, edit); }, key);
}

void MainWindow::editSelectedFill(const QString& control) {
  const std::int32_t id = selectedFillId();
  const Fill* current = id ? document_->project().findFill(id) : nullptr;
  if (!current) return;
  const Fill values = fillPanel_->values();
  Fill edited = *current;
  edited.start = values.start;
  edited.end = values.end;
  edited.mW = values.mW;
  edited.mU = values.mU;
  edited.mD = values.mD;
  edited.random = values.random;
  edited.seed = values.seed;
  edited.resample = values.resample;
  edited.followScalp = values.followScalp;
  // Only the steps of one slider drag or spin box edit merge into one undo step; a tick or a
  // choice is a step of its own.
  const QString key = control.isEmpty()
                          ? QString()
                          : QString("fill:%1:%2:%3").arg(id).arg(control).arg(editSession_);
  applyChange(
      tr("Change fill"), [&] { return updateFill(document_->project(), edited); }, key);
}

bool MainWindow::createFill(const Fill& values) {
  const Project& project = document_->project();
  if (!project.findTuft(values.start) || !project.findTuft(values.end)) {
    reportError(tr("New fill"), tr("Choose a start and an end tuft for the fill first"));
    return false;
  }
  EditResult made;
  if (!applyChange(tr("New fill"), [&] {
        made = addFill(project, values);
        return made.project;
      }))
    return false;
  tools_->select({Selection::Kind::Fill, made.id});
  statusLabel_->setText(
      tr("Fill %1 made %2 tufts").arg(made.id).arg(document_->generatedTufts(made.id).size()));
  return true;
}

bool MainWindow::deleteSelection() {
  const Selection s = tools_->selection();
  const Project& project = document_->project();
  if (s.kind == Selection::Kind::Fill && project.findFill(s.id)) {
    if (!applyChange(tr("Delete fill"), [&] { return deleteFill(project, s.id); })) return false;
    tools_->select({});
    statusLabel_->setText(tr("Fill %1 deleted").arg(s.id));
    return true;
  }
  if (s.kind != Selection::Kind::Tuft || !project.findTuft(s.id)) {
    reportError(tr("Delete"),
                s.kind == Selection::Kind::Tuft
                    ? tr("Generated tufts belong to their fill: delete or bake the fill")
                    : tr("Select a tuft or a fill to delete"));
    return false;
  }
  EditResult deleted;
  if (!applyChange(tr("Delete tuft"), [&] {
        deleted = deleteTuft(project, s.id);
        return deleted.project;
      }))
    return false;
  tools_->select({});
  const auto removedFills = static_cast<int>(deleted.removedFills.size());
  statusLabel_->setText(
      removedFills
          ? tr("Tuft %1 deleted, with the %2 fill(s) that used it").arg(s.id).arg(removedFills)
          : tr("Tuft %1 deleted").arg(s.id));
  return true;
}

bool MainWindow::duplicateSelection() {
  return addDerivedTuft(tr("Duplicate"), tr("Duplicate tuft"), duplicateTuft);
}

bool MainWindow::mirrorSelection() {
  return addDerivedTuft(tr("Mirror"), tr("Mirror tuft"), mirrorTuft);
}

bool MainWindow::addDerivedTuft(const QString& title, const QString& text,
                                EditResult (*edit)(const Project&, std::int32_t,
                                                   const HeadSurface&)) {
  const Selection s = tools_->selection();
  if (s.kind != Selection::Kind::Tuft || !document_->project().findTuft(s.id)) {
    reportError(title, tr("Select a drawn tuft first"));
    return false;
  }
  EditResult made;
  if (!applyChange(text, [&] {
        made = edit(document_->project(), s.id, *document_->head().surface);
        return made.project;
      }))
    return false;
  tools_->select({Selection::Kind::Tuft, made.id});
  return true;
}

bool MainWindow::bakeSelectedFill() {
  const std::int32_t id = selectedFillId();
  if (id == 0) {
    reportError(tr("Bake"), tr("Select a fill to bake"));
    return false;
  }
  return bakeWithProgress(tr("Bake fill"), [this, id] {
    return bakeFill(document_->project(), id, *document_->head().surface);
  });
}

bool MainWindow::bakeAllFills() {
  if (document_->project().fills.empty()) {
    reportError(tr("Bake"), tr("The hairstyle has no fills to bake"));
    return false;
  }
  return bakeWithProgress(tr("Bake all fills"), [this] {
    return tuft::bakeAllFills(document_->project(), *document_->head().surface);
  });
}

bool MainWindow::bakeWithProgress(const QString& text, const std::function<Project()>& bake) {
  std::unique_ptr<DocumentState> built;
  try {
    runWithProgress(this, tr("Baking..."), [&] {
      built = Document::build(bake(), projectFolder(document_->path()), document_->state());
    });
  } catch (const tuft::Error& e) {
    reportError(text, QString::fromStdString(e.what()));
    return false;
  }
  document_->change(text, std::move(built));
  tools_->select({});
  return true;
}

bool MainWindow::newProject() {
  std::unique_ptr<DocumentState> built;
  try {
    runWithProgress(this, tr("Loading the head..."), [&] {
      built = Document::build(Document::emptyProject(), "", document_->state());
    });
  } catch (const tuft::Error& e) {
    reportError(tr("New project"), QString::fromStdString(e.what()));
    return false;
  }
  tools_->setTool(Tool::Select);
  tools_->select({});
  document_->adopt(std::move(built), QString());
  view_->resetView();
  view_->scheduleRender();
  return true;
}

bool MainWindow::openProject(const QString& path) {
  std::unique_ptr<DocumentState> built;
  try {
    runWithProgress(this, tr("Opening %1...").arg(QFileInfo(path).fileName()),
                    [&] { built = Document::read(path.toStdString()); });
  } catch (const tuft::Error& e) {
    reportError(tr("Open"), QString::fromStdString(e.what()));
    return false;
  }
  tools_->setTool(Tool::Select);
  tools_->select({});
  document_->adopt(std::move(built), QFileInfo(path).absoluteFilePath());
  view_->resetView();
  view_->scheduleRender();
  statusLabel_->setText(tr("Opened %1").arg(path));
  return true;
}

bool MainWindow::saveProjectAs(const QString& path) {
  QString target = path;
  if (!target.endsWith(".json", Qt::CaseInsensitive)) target += ".tuft.json";
  try {
    document_->save(QFileInfo(target).absoluteFilePath());
  } catch (const tuft::Error& e) {
    reportError(tr("Save"), QString::fromStdString(e.what()));
    return false;
  }
  if (recovery_) recovery_->discard();
  recoveryDirty_ = false;
  statusBar()->showMessage(tr("Saved %1").arg(target), 5000);
  return true;
}

bool MainWindow::save() {
  if (document_->path().isEmpty()) {
    saveAsDialog();
    return !document_->isModified();
  }
  return saveProjectAs(document_->path());
}

bool MainWindow::importHead(const QString& path, const QString& up, const QString& front) {
  Project project = document_->project();
  HeadReference head;
  head.builtin.clear();
  head.path = QFileInfo(path).absoluteFilePath().toStdString();
  head.up = up.toStdString();
  head.front = front.toStdString();
  project.head = head;
  std::unique_ptr<DocumentState> built;
  try {
    runWithProgress(this, tr("Importing %1...").arg(QFileInfo(path).fileName()), [&] {
      built = Document::build(project, projectFolder(document_->path()), document_->state());
    });
  } catch (const tuft::Error& e) {
    reportError(tr("Import head"), QString::fromStdString(e.what()));
    return false;
  }
  document_->change(tr("Import head"), std::move(built));
  view_->resetView();
  view_->scheduleRender();
  return true;
}

bool MainWindow::exportHair(const QString& path) {
  std::vector<std::string> written;
  try {
    runWithProgress(this, tr("Exporting %1...").arg(QFileInfo(path).fileName()), [&] {
      written = vtk::writeHair(document_->mesh(), path.toStdString(), document_->project().name);
    });
  } catch (const tuft::Error& e) {
    reportError(tr("Export hair"), QString::fromStdString(e.what()));
    return false;
  }
  QStringList names;
  for (const std::string& file : written)
    names << QFileInfo(QString::fromStdString(file)).fileName();
  statusBar()->showMessage(tr("Exported %1").arg(names.join(tr(" and "))), 5000);
  return true;
}

bool MainWindow::saveScreenshot(const QString& path) {
  try {
    vtk::writePng(view_->capture(), path.toStdString());
  } catch (const tuft::Error& e) {
    reportError(tr("Screenshot"), QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  return true;
}

void MainWindow::offerRecovery() {
  if (!recovery_) return;
  const std::vector<RecoveryFile> orphans = recovery_->orphans();
  if (orphans.empty()) return;
  const RecoveryFile& file = orphans.front();
  const QString what = file.originalPath.isEmpty() ? tr("an unsaved project")
                                                   : QFileInfo(file.originalPath).fileName();
  const bool recover =
      !options_.interactive ||
      QMessageBox::question(this, tr("Recover unsaved changes"),
                            tr("The modeler did not exit cleanly. Recover the unsaved changes to "
                               "%1 from %2?")
                                .arg(what, file.written.toString(Qt::TextDate)),
                            QMessageBox::Yes | QMessageBox::No,
                            QMessageBox::Yes) == QMessageBox::Yes;
  if (!recover) {
    Recovery::remove(file);
    return;
  }
  try {
    const Project recovered = Recovery::read(file);
    const std::string recoveredFolder = projectFolder(file.path);
    // The saved file (when there is one) is the state before: undo goes back to it.
    std::unique_ptr<DocumentState> base;
    if (!file.originalPath.isEmpty() && QFileInfo::exists(file.originalPath))
      base = Document::read(file.originalPath.toStdString());
    else
      base = Document::build(Document::emptyProject(), "", nullptr);
    document_->adopt(std::move(base), file.originalPath);
    document_->change(tr("Recover unsaved changes"),
                      Document::build(recovered, recoveredFolder, document_->state()));
  } catch (const tuft::Error& e) {
    reportError(tr("Recover"), QString::fromStdString(e.what()));
    return;
  }
  Recovery::remove(file);
  view_->resetView();
  view_->scheduleRender();
  statusLabel_->setText(tr("Recovered the unsaved changes; save them to keep them"));
}

void MainWindow::writeRecovery() {
  if (!recovery_ || !recoveryDirty_) return;
  recoveryDirty_ = false;
  if (!document_->isModified()) {
    recovery_->discard();
    return;
  }
  // Head paths relative to the recovery folder: the file must load like any project file.
  recovery_->write(document_->projectForFolder(recovery_->folder().toStdString()),
                   document_->path());
}

bool MainWindow::maybeDiscard() {
  if (!document_->isModified()) return true;
  if (!options_.interactive) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"), tr("The hairstyle has unsaved changes. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return save();
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeDiscard()) {
    event->ignore();
    return;
  }
  if (recovery_) recovery_->discard();
  event->accept();
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(kRecentKey).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentFiles) recent.removeLast();
  settings.setValue(kRecentKey, recent);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  const QStringList recent = QSettings().value(kRecentKey).toStringList();
  for (const QString& path : recent) {
    QAction* a = recentMenu_->addAction(QFileInfo(path).fileName());
    a->setToolTip(path);
    a->setStatusTip(path);
    connect(a, &QAction::triggered, this, [this, path] {
      if (maybeDiscard()) openProject(path);
    });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::openDialog() {
  if (!maybeDiscard()) return;
  const QString start = document_->path().isEmpty()
                            ? QString::fromStdString(vtk::dataDirectory() + "/samples")
                            : QFileInfo(document_->path()).absolutePath();
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open hairstyle"), start, tr("Tuft projects (*.tuft.json *.json);;All files (*)"));
  if (!path.isEmpty()) openProject(path);
}

void MainWindow::saveAsDialog() {
  const QString start = document_->path().isEmpty()
                            ? QString::fromStdString(document_->project().name) + ".tuft.json"
                            : document_->path();
  const QString path = QFileDialog::getSaveFileName(this, tr("Save hairstyle"), start,
                                                    tr("Tuft projects (*.tuft.json)"));
  if (!path.isEmpty()) saveProjectAs(path);
}

void MainWindow::importHeadDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Import head"), QString(), tr("Meshes (*.obj *.ply *.stl *.vtp);;All files (*)"));
  if (path.isEmpty()) return;
  // The file's own axes: what is up in it and where its face looks.
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Head orientation"));
  auto* form = new QFormLayout(&dialog);
  auto* up = new QComboBox;
  auto* front = new QComboBox;
  const QStringList axes = {"+x", "-x", "+y", "-y", "+z", "-z"};
  up->addItems(axes);
  front->addItems(axes);
  up->setCurrentText("+z");
  front->setCurrentText("-y");
  form->addRow(new QLabel(tr("Axes of %1 as stored:").arg(QFileInfo(path).fileName())));
  form->addRow(tr("Up axis"), up);
  form->addRow(tr("Face looks towards"), front);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  importHead(path, up->currentText(), front->currentText());
}

void MainWindow::exportDialog() {
  QString base = document_->path().isEmpty() ? QString::fromStdString(document_->project().name)
                                             : document_->path();
  if (base.endsWith(".tuft.json")) base.chop(10);
  QString selected;
  const QString path = QFileDialog::getSaveFileName(this, tr("Export hair"), base + ".vtp",
                                                    formatFilter(), &selected);
  if (path.isEmpty()) return;
  QString target = path;
  if (QFileInfo(target).suffix().isEmpty()) {
    // The extension of the chosen filter, "VTP files (*.vtp)" -> ".vtp".
    const int star = selected.indexOf("*.");
    if (star >= 0) target += selected.mid(star + 1, selected.indexOf(')', star) - star - 1);
  }
  exportHair(target);
}

void MainWindow::screenshotDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "hair.png",
                                                    tr("PNG pictures (*.png)"));
  if (!path.isEmpty()) saveScreenshot(path);
}

} // namespace tuft::modeler
