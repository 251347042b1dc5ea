#pragma once
//! \file mainwindow.h
//! The modeler's main window: the 3D view in the middle, the tuft list on the left, the
//! panels on the right, the File/Edit/View/Tools menus, and the status bar that says what the
//! current tool expects next.

#include "tools.h"

#include "tuft/edits.h"
#include "tuft/presets.h"
#include "tuft/project.h"
#include "tuft/selection_edits.h"

#include <QMainWindow>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <vector>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QScrollArea;
class QTimer;
class QTreeWidget;
class QTreeWidgetItem;

namespace tuft::modeler {

class DefaultsPanel;
class Document;
class FillPanel;
class FillPreview;
class HairView;
class Recovery;
class ReferenceImages;
class ReferencePanel;
class SwingPanel;
class SwingPreview;
class TransformPanel;
class TuftPanel;
class TuftTree;

//! How a main window behaves outside the user's control.
struct MainWindowOptions {
  bool autosave = true;    //!< write a recovery file every 30 s and after each burst of changes
  QString recoveryFolder;  //!< where (empty: the application data folder)
  bool interactive = true; //!< errors and questions in message boxes; false: errors go to
                           //!< lastError() and the status bar, questions get their default answer
  bool timing = false;     //!< print timings (first frame, each rebuild) to stderr
  int statusMessageMs = 6000; //!< how long a status message stays before the status bar
                              //!< says again what the current state expects
};

//! Whether `path` is one of the bundled samples (data/samples): those open as untitled copies.
bool isBundledSample(const QString& path);
//! Why `path` is not a tuft project, in words (a PNG picture, a PLY mesh, a binary file, text
//! that is no JSON object), judged from its first bytes; empty when it may be one (or cannot
//! be read: the project reader names that).
QString notAProjectFile(const QString& path);
//! The bundled samples (data/samples/*.tuft.json), by name: File > Insert Sample offers them.
QStringList bundledSamples();

//! The main window.
class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(const MainWindowOptions& options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const { return document_; }
  HairView* view() const { return view_; }
  ToolController* tools() const { return tools_; }
  TuftPanel* tuftPanel() const { return tuftPanel_; }
  FillPanel* fillPanel() const { return fillPanel_; }
  //! The Transform panel (transform_panel.h): a move, turn and scale of the selected tufts.
  TransformPanel* transformPanel() const { return transformPanel_; }
  //! The 3D view's preview of the span the fill panel's choices cover (mainwindow_fill.cpp).
  FillPreview* fillPreview() const { return fillPreview_.get(); }
  DefaultsPanel* defaultsPanel() const { return defaultsPanel_; }
  TuftTree* tuftTree() const { return tree_; }
  //! The Swing preview (swing.h) and its dock's panel (mainwindow_swing.cpp).
  SwingPreview* swing() const { return swing_; }
  SwingPanel* swingPanel() const { return swingPanel_; }
  //! The reference images in the view, and their dialog (references.h), made when first asked.
  ReferenceImages* references() const { return references_; }
  ReferencePanel* referencePanel();
  QDockWidget* swingDock() const { return swingDock_; }
  //! Turns the Swing preview on or off (the "swing" action does); editing is off while it
  //! runs. False (and reported) when it cannot start.
  bool setSwing(bool on);
  //! A menu action by its object name (e.g. "undo", "draw", "view-front").
  QAction* action(const QString& name) const;
  //! What the status bar says: the last message while it lasts, then the current state.
  QString statusText() const;
  //! What the status bar says once messages have timed out: what the current tool and
  //! selection expect next.
  QString stateText() const;
  //! Shows `message` in the status bar for options().statusMessageMs, then the state again;
  //! an empty message shows the state at once.
  void showStatus(const QString& message);
  //! The last error shown.
  const QString& lastError() const { return lastError_; }

  //! A new, empty project on the builtin head. Returns false when the head cannot be loaded.
  bool newProject();
  //! Opens a project file; on failure the current project stays and false is returned.
  bool openProject(const QString& path);
  //! Saves to `path` (the project's file from then on).
  bool saveProjectAs(const QString& path);
  //! Saves to the project's file, or asks for one.
  bool save();
  //! Puts the hairstyle on a head read from `path` (OBJ, PLY, STL, VTP) with its axes.
  bool importHead(const QString& path, const QString& up = "+z", const QString& front = "-y");
  //! Writes the hair in the format of the extension (see tuft::vtk::hairFormats).
  bool exportHair(const QString& path);
  //! Writes the 3D view as a PNG.
  bool saveScreenshot(const QString& path);
  //! Offers the newest recovery file left by a modeler that did not exit cleanly.
  void offerRecovery();
  //! Writes the recovery file now if the project changed since the last write (the timers
  //! call this).
  void writeRecovery();
  //! The recovery file of this window (null without autosave).
  Recovery* recovery() const { return recovery_.get(); }

  //! Edits of the selection; each is one undo step. They return false (and report why)
  //! when the edit is refused.
  bool createFill(const tuft::Fill& values);
  bool deleteSelection();
  bool duplicateSelection();
  bool mirrorSelection();
  //! Unlinks the selected tuft from its mirror twin (mainwindow_symmetry.cpp); false (and
  //! reported) without one.
  bool unlinkSelectedTwin();
  bool bakeSelectedFill();
  bool bakeAllFills();

  //! Many tufts at once (mainwindow_groups.cpp, tuft/groups.h, tuft/selection_edits.h). Each
  //! is one undo step; false (and reported) when refused: nothing selected, a locked tuft.
  //! Moves, turns and scales the selected drawn tufts about H, roots kept on the scalp (with
  //! Symmetry on, their twins follow).
  bool transformSelection(const tuft::SelectionTransform& transform);
  //! A new group of the selected drawn tufts, named `name` (empty: "Group <id>"); the tufts
  //! leave the groups they were in.
  bool groupSelection(const QString& name = {});
  //! The selected group (selectedGroupId) dissolved: its tufts stay, in no group.
  bool ungroupSelected();
  bool renameSelectedGroup(const QString& name);
  bool setSelectedGroupHidden(bool hidden);
  bool setSelectedGroupLocked(bool locked);
  //! Shows every hidden group again, in one step.
  bool showAllGroups();
  //! The two selected drawn tufts linked as mirror twins (tuft/symmetry.h), geometry unchanged.
  bool linkSelectedTwins();
  //! The group a group action applies to: the one whose row is current in the list, else the
  //! group of the primary selected tuft; 0 for none.
  std::int32_t selectedGroupId() const;
  //! The name the next Group or Rename dialog answers with, instead of asking (for scripts and
  //! tests); an empty one cancels it.
  void setNextGroupName(const QString& name) { nextGroupName_ = name.isNull() ? "" : name; }

  //! Presets (mainwindow_presets.cpp, tuft/presets.h). Saves the selected tufts (with the fills
  //! between them), or the selected fill with its two tufts, as a preset file; false (and reported)
  //! when nothing fits or the file cannot be written.
  bool saveSelectionAsPreset(const QString& path);
  //! Inserts a preset file's tufts and fills, fitted to this head, as one undo step, and
  //! selects the first fill (else tuft) inserted. False (and reported) for a bad file.
  bool insertPresetFile(const QString& path);
  //! Inserts every tuft and fill of a project file (a bundled sample) the same way.
  bool insertSample(const QString& path);
  //! The file the next preset dialog answers with, instead of asking (for scripts and tests);
  //! an empty one cancels it.
  void setNextPresetFile(const QString& path) { nextPresetFile_ = path.isNull() ? "" : path; }

protected:
  void closeEvent(QCloseEvent* event) override;
  //! Undo and redo keys in a spin box of this window: its typed value is committed, then the
  //! window's undo or redo runs (a spin box would otherwise take them for its own text).
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void buildActions();
  void buildMenus();
  void buildDocks();
  void buildSwing();
  void buildReferences(); // references.cpp
  //! The Symmetry toggle and Unlink Twin (mainwindow_symmetry.cpp).
  void buildSymmetry();
  //! The Group menu, its actions and the list's context menu (mainwindow_groups.cpp).
  void buildGroups();
  //! The selected drawn tufts for an edit named `title`; empty (and reported) when none is
  //! selected or one is locked.
  std::vector<std::int32_t> editableSelection(const QString& title);
  //! With Symmetry on, tuft::oneOfEachTwin of `ids` (an edit goes to one of the two and reaches
  //! the other through withTwinsFollowing); `ids` otherwise.
  std::vector<std::int32_t> oneOfEachTwin(const std::vector<std::int32_t>& ids) const;
  //! With Symmetry on, InvalidInput naming the first twin of `ids` that is in a locked group
  //! (an edit would change it); nothing otherwise.
  void refuseLockedTwins(const std::vector<std::int32_t>& ids) const;
  //! `edited` with the twin of each of `ids` made its mirror image again when symmetry is on
  //! (refuseLockedTwins first).
  tuft::Project withTwinsFollowing(const tuft::Project& edited,
                                   const std::vector<std::int32_t>& ids) const;
  //! The name for a group: setNextGroupName's, else a dialog's (null: cancelled).
  QString groupName(const QString& title, const QString& current);
  //! `edited` with the twin of tuft `id` made its mirror image again when symmetry is on
  //! (refuseLockedTwins first).
  tuft::Project withTwinFollowing(const tuft::Project& edited, std::int32_t id) const;
  //! One spring parameter of the hairstyle ("stiffness", "gravityPower", "dragForce") as an
  //! undo step; the steps of one spin box edit merge.
  void editSpring(const QString& field, double value);
  //! The Swing panel and preview after a project change.
  void swingProjectChanged();
  void updateSwingNote();
  void connectDocument();
  void projectChanged();
  void selectionChanged();
  void updatePanels();
  void updateTitle();
  void updateCounts();
  //! The state in the status bar, unless a message is still showing.
  void showState();
  bool maybeDiscard();
  void reportError(const QString& title, const QString& message);
  //! Makes the project `edit` returns the current one as one undo step named `text` (none when
  //! it changes nothing); reports a refused edit (a tuft::Error from `edit` or from building
  //! its result) and returns false.
  bool applyChange(const QString& text, const std::function<tuft::Project()>& edit,
                   const QString& mergeKey = {});
  //! Duplicate and Mirror: a new tuft made from the selected one by `edit`, then selected.
  bool addDerivedTuft(const QString& title, const QString& text,
                      tuft::EditResult (*edit)(const tuft::Project&, std::int32_t,
                                               const tuft::HeadSurface&));
  //! Builds the project `bake` returns off the GUI thread and makes it one undo step.
  bool bakeWithProgress(const QString& text, const std::function<tuft::Project()>& bake);
  //! `edit` applied to every selected drawn tuft (`allSelected`), or to the primary one alone
  //! (a rename), with the twins following under Symmetry; one undo step.
  void editSelectedTuft(const QString& text, const QString& property,
                        const std::function<void(tuft::Tuft&)>& edit, bool allSelected = true);
  //! `control`: the slider or spin box being dragged (its steps merge), empty for a one-shot
  //! change.
  void editSelectedFill(const QString& control);
  std::int32_t selectedFillId() const;
  //! The fill panel's choices (mainwindow_fill.cpp): whether a choice of the selected fill's
  //! ends makes it a full circle that the user has not confirmed (it is then not made).
  bool unconfirmedFullCircle(const tuft::Fill& current, const tuft::Fill& values) const;
  //! The preview of the span and the panel's note while Start, End or Direction are being
  //! chosen (from the first choice until a fill is made or the selection changes).
  void updateFillPreview();
  //! The panel's Go once around: the selected fill made a full circle from its Start tuft.
  void confirmFullCircle();
  void addRecent(const QString& path);
  void updateRecentMenu();
  void openDialog();
  void saveAsDialog();
  void importHeadDialog();
  void exportDialog();
  void screenshotDialog();
  //! The preset actions and menu entries (mainwindow_presets.cpp).
  void buildPresets();
  //! The preset file to save (`save`) or insert: setNextPresetFile's, else a file dialog's.
  QString presetFileName(bool save);
  //! The user tufts a preset of the selection takes: the selected tufts, or the selected fill's
  //! two; none for other selections.
  std::vector<std::int32_t> presetSelection() const;
  bool insertPreset(const tuft::Preset& preset, const QString& text, const QString& what);

  MainWindowOptions options_;
  Document* document_;
  HairView* view_;
  ToolController* tools_;
  TuftTree* tree_;
  DefaultsPanel* defaultsPanel_;
  TuftPanel* tuftPanel_;
  FillPanel* fillPanel_;
  TransformPanel* transformPanel_ = nullptr;
  QLabel* statusLabel_;
  QLabel* countLabel_;
  QTimer* statusTimer_ = nullptr;
  QScrollArea* propertyScroll_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  std::vector<QAction*> actions_;
  std::unique_ptr<Recovery> recovery_;
  QTimer* autosaveTimer_ = nullptr;
  QTimer* burstTimer_ = nullptr;
  bool recoveryDirty_ = false;
  int editSession_ = 0;
  QString lastError_;
  std::unique_ptr<FillPreview> fillPreview_;
  SwingPreview* swing_ = nullptr;
  SwingPanel* swingPanel_ = nullptr;
  QDockWidget* swingDock_ = nullptr;
  QTimer* swingNoteTimer_ = nullptr;
  ReferenceImages* references_ = nullptr;
  ReferencePanel* referencePanel_ = nullptr;
  bool choosingFill_ = false;        // the preview is shown (see updateFillPreview)
  bool fullCircleConfirmed_ = false; // during confirmFullCircle
  QString nextPresetFile_;           // null: ask (setNextPresetFile)
  QString nextGroupName_;            // null: ask (setNextGroupName)
};

} // namespace tuft::modeler
