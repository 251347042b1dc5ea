//! \file mainwindow_menus.cpp
//! The main window's actions, menus and tool bars, the recent files, and the file dialogs.

#include "mainwindow.h"

#include "document.h"
#include "hairview.h"
#include "panels.h"

#include "tuft/vtk/head_io.h"
#include "tuft/vtk/writers.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QMenuBar>
#include <QSettings>
#include <QToolBar>
#include <QUndoStack>

namespace tuft::modeler {

namespace {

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
  // The stack renames the action after every step ("Undo Draw tuft"): the menu shows that,
  // the tool bar button keeps one short label (its tool tip names the step), so that the
  // buttons after it never move under the pointer.
  undo->setIconText(tr("Undo"));
  actions_.push_back(undo);
  QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setObjectName("redo");
  redo->setShortcuts({QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")});
  redo->setIconText(tr("Redo"));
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
  // The Swing preview (mainwindow_swing.cpp): the hair on its spring bones, the head rocking.
  QAction* swing = add("swing", tr("S&wing"), QKeySequence("W"), {});
  swing->setCheckable(true);
  swing->setStatusTip(tr("Rock the head and let the hair swing on its spring bones"));
  connect(swing, &QAction::toggled, this, [this](bool on) { setSwing(on); });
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
  viewMenu->addSeparator();
  viewMenu->addAction(action("swing"));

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
  // A checked button (the current tool, toon shading on) in the selection colour: the
  // style's own sunken frame is hard to tell from a raised one. Every state has the same
  // border and padding, so that no button changes size (and moves the others) when toggled.
  bar->setStyleSheet("QToolButton { border: 1px solid transparent; border-radius: 3px; "
                     "padding: 3px 5px; }"
                     "QToolButton:hover { border-color: palette(mid); }"
                     "QToolButton:checked { background-color: palette(highlight); "
                     "color: palette(highlighted-text); border-color: palette(shadow); }");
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
  bar->addAction(action("swing"));

  // The draw tool's settings on a row of their own.
  addToolBarBreak();
  QToolBar* drawBar = addToolBar(tr("Drawing"));
  drawBar->setObjectName("drawToolbar");
  drawBar->setMovable(false);
  drawBar->addWidget(defaultsPanel_);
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
