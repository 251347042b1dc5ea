//! What the modeler's QTests share: input sent as the X server delivers it, readers of the
//! document, the hair and the "Tufts and fills" list, and ModelerTest, the base of the test
//! classes (one a topic: test_modeler_drawing.cpp, test_modeler_editing.cpp,
//! test_modeler_files.cpp, test_modeler_styles.cpp), which makes windows and draws tufts in
//! them. The tests need an X display (the ctest fixture's Xvfb); the xcb platform is forced
//! (modeler_main.cpp), since the offscreen one draws black framebuffers.
#pragma once

#include "document.h"
#include "hairview.h"
#include "mainwindow.h"
#include "panels.h"

#include "tuft/project.h"

#include <QEvent>
#include <QObject>
#include <QPoint>
#include <QString>
#include <QTemporaryDir>

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <utility>
#include <vector>

class QComboBox;
class QTreeWidget;
class QWidget;
class vtkPolyData;

namespace tuft::modeler::testing {

//! Options of a window that asks nothing (no dialogs); autosave on, into `recoveryFolder`,
//! when one is given.
MainWindowOptions quietOptions(const QString& recoveryFolder = {});

// --- Input ---

//! Mouse input as an X server delivers it: press, release and, for a double click, a
//! double-click event and a second release. Sent straight to the view (QTest::mouseMove would
//! move the real pointer and deliver later).
void send(QWidget* widget, QEvent::Type type, const QPoint& at, Qt::MouseButton button,
          Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier);
//! A move to `at`, then a left press and release there (with `modifiers` held: Ctrl-click).
void click(QWidget* widget, const QPoint& at, Qt::KeyboardModifiers modifiers = Qt::NoModifier);
//! A click, then the double-click event and the second release.
void doubleClick(QWidget* widget, const QPoint& at);
//! A left press at `from`, `steps` moves with the button down to `to`, a release there (with
//! `modifiers` held: Ctrl+drag).
void drag(QWidget* widget, const QPoint& from, const QPoint& to, int steps = 8,
          Qt::KeyboardModifiers modifiers = Qt::NoModifier);
//! A key pressed as the X server delivers it, to the window (shortcuts included). Shortcuts go
//! to the active window only, and the modeler tests running beside this one have windows on the
//! same display: the window is made active first. False when it does not become active.
bool pressKey(QWidget* window, Qt::Key key, Qt::KeyboardModifiers modifiers = Qt::NoModifier);
//! Chooses the item with `data` in a combo box as a user would (the panel reports it).
void choose(QComboBox* box, int data);
//! Chooses the fill panel's start and end tufts.
void chooseFillEnds(FillPanel& panel, std::int32_t start, std::int32_t end);

// --- The head and the hair ---

//! Where `world` is shown in the view, in widget pixels.
QPoint screenPoint(HairView* view, const Vec3& world);
//! A point on the scalp: the ray from H in `direction` leaves the head there.
Vec3 scalp(const Document& document, const Vec3& direction);
//! The diagonal of the head's bounding box.
double headSize(const Document& document);
//! Distance from `p` to the head surface along the view ray through it: 0 when `p` is the
//! first surface point the camera sees there.
double distanceToHeadAlongView(const Document& document, HairView* view, const Vec3& p);
//! The largest Radius of the swept vertices of one tuft.
double maxRadius(const Document& document, std::int32_t id);
//! The screen point of the middle control point of the user tuft `id`: a click there picks it.
QPoint tuftPoint(MainWindow& window, std::int32_t id);
//! The tuft ids of the cells of the hair polydata.
std::set<int> cellTuftIds(vtkPolyData* hair);
//! Whether the document's hair is exactly what a build from scratch makes of its project (no
//! swept tuft was taken from the cache after a change that should have re-swept it).
bool hairIsFresh(const Document& document);

// --- The "Tufts and fills" list ---

//! The number of rows under the fill `fillId` (rows of kind `kindFill`), -1 without its row.
int treeChildren(QTreeWidget* tree, int kindFill, std::int32_t fillId);

//! A row of the "Tufts and fills" list as (kind, id, label).
struct TreeRow {
  int kind;
  std::int32_t id;
  QString label;
  bool operator==(const TreeRow& o) const {
    return kind == o.kind && id == o.id && label == o.label;
  }
};

//! The rows of the list, children after their fill.
std::vector<TreeRow> treeRows(QTreeWidget* tree);
//! The rows the list must show for the document: its tufts, then each fill and its tufts.
std::vector<TreeRow> expectedTreeRows(const Document& document);
//! Whether the rows match, fill labels aside (their text is checked elsewhere).
bool sameRows(std::vector<TreeRow> shown, const std::vector<TreeRow>& expected);
//! The list as the X server shows it, against the list painted afresh: a list that changed but
//! was not repainted differs. Both pictures are saved to the test output folder when they
//! differ.
bool listOnScreenIsCurrent(QTreeWidget* tree);

// --- Windows ---

//! A copy of a bundled sample in `folder`, opened in a new window made by `make`.
std::unique_ptr<MainWindow>
openSampleCopy(const QTemporaryDir& folder, const QString& sample,
               const std::function<std::unique_ptr<MainWindow>()>& make);

//! The base of the modeler's test classes: a temporary folder of the test, the check that the
//! view really renders, and windows and tufts made through the window's own input.
class ModelerTest : public QObject {
  Q_OBJECT

public:
  //! The modeler that recoveryAfterKill kills (this program run with --recovery-victim): it
  //! draws two tufts with autosave on, waits until the autosave timer has written them,
  //! saves what it has to `expected`, prints "ready" and runs until it is killed. Defined in
  //! test_modeler_files.cpp, beside recoveryAfterKill.
  int runRecoveryVictim(const QString& folder, const QString& expected);

protected:
  //! A shown main window on an empty project (the builtin head), front view.
  std::unique_ptr<MainWindow> makeWindow(const MainWindowOptions& options = quietOptions());
  //! Draws a tuft through the view: a click on the head at the scalp point in `direction`,
  //! then clicks at `offsets` (pixels from the root) on the camera-facing plane, then Enter.
  //! Returns the new tuft's id.
  std::int32_t drawTuft(MainWindow& window, const Vec3& direction,
                        const std::vector<QPoint>& offsets);
  //! Two short tufts drawn with drawTuft, one on each side of the back of the head.
  std::pair<std::int32_t, std::int32_t> drawTwoBackTufts(MainWindow& window);
  //! Three short tufts drawn with drawTuft in the front view: right, left and middle of the
  //! crown (0 for one that could not be drawn).
  std::vector<std::int32_t> drawThree(MainWindow& window);
  //! The scripted session of the screenshot test, the undo test and the file tests: the
  //! project after each of its steps, the empty one first (none when a drawing failed).
  std::vector<Project> scriptedSession(MainWindow& window);
  //! `step` is one undo step that gives `expected` of the project before it, its hair
  //! rebuilt fresh; undo gives the project before it, redo the one after again. Names `what`
  //! in failures.
  void oneStep(MainWindow& window, const char* what, const std::function<void()>& step,
               const std::function<Project(const Project&)>& expected);

  QTemporaryDir temp_;

private slots:
  void initTestCase();
};

// --- The test classes, one a topic file; modeler_main.cpp runs the one a function is in ---

std::unique_ptr<QObject> makeDrawingTest();       //!< test_modeler_drawing.cpp
std::unique_ptr<QObject> makeEditingTest();       //!< test_modeler_editing.cpp
std::unique_ptr<QObject> makeFilesTest();         //!< test_modeler_files.cpp
std::unique_ptr<QObject> makeFillDirectionTest(); //!< test_modeler_fill_direction.cpp
std::unique_ptr<QObject> makeStylesTest();        //!< test_modeler_styles.cpp
std::unique_ptr<QObject> makeFirstHourTest();     //!< test_modeler_first_hour.cpp
std::unique_ptr<QObject> makeOutsideTest();       //!< test_modeler_outside.cpp
std::unique_ptr<QObject> makeExportInputsTest();  //!< test_modeler_export_inputs.cpp
std::unique_ptr<QObject> makeKeepOutsideTest();   //!< test_modeler_keep_outside.cpp
std::unique_ptr<QObject> makeSwingTest();         //!< test_modeler_swing.cpp
std::unique_ptr<QObject> makePresetsTest();       //!< test_modeler_presets.cpp
std::unique_ptr<QObject> makeReferencesTest();    //!< test_modeler_references.cpp
std::unique_ptr<QObject> makeSymmetryTest();      //!< test_modeler_symmetry.cpp
std::unique_ptr<QObject> makeSelectionTest();     //!< test_modeler_selection.cpp
std::unique_ptr<QObject> makeGroupsTest();        //!< test_modeler_groups.cpp

} // namespace tuft::modeler::testing
