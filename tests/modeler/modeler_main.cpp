//! The main of tuft_modeler_tests: runs the test class that owns each test function named on
//! the command line (every class when none is named), with QTest's options; or, with
//! `--recovery-victim FOLDER EXPECTED`, the modeler that recoveryAfterKill kills.

#include "modeler_support.h"

#include <QApplication>
#include <QMetaMethod>
#include <QStringList>
#include <QSurfaceFormat>
#include <QTest>

#include <QVTKOpenGLNativeWidget.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

using namespace tuft::modeler::testing;

namespace {

// Whether `object`'s own class (not a base) declares the slot `function` (a name as QTest
// takes it, perhaps with ":data tag").
bool declares(const QObject& object, const QString& function) {
  const QMetaObject* meta = object.metaObject();
  const QByteArray signature = (function.section(':', 0, 0) + "()").toLatin1();
  const int index = meta->indexOfMethod(signature.constData());
  return index >= meta->methodOffset() && meta->method(index).methodType() == QMetaMethod::Slot;
}

} // namespace

int main(int argc, char* argv[]) {
  // The xcb platform: the offscreen one draws black framebuffers for VTK.
  qputenv("QT_QPA_PLATFORM", "xcb");
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  // Recent files and settings of the tests stay out of the user's.
  QApplication::setOrganizationName("tuft-tests");
  QApplication::setApplicationName("tuft-modeler-tests");
  QTest::setMainSourcePath(__FILE__);
  if (argc == 4 && QString(argv[1]) == "--recovery-victim") {
    ModelerTest victim;
    return victim.runRecoveryVictim(argv[2], argv[3]);
  }

  std::vector<std::unique_ptr<QObject>> classes;
  classes.push_back(makeDrawingTest());
  classes.push_back(makeEditingTest());
  classes.push_back(makeFilesTest());
  classes.push_back(makeFillDirectionTest());
  classes.push_back(makeStylesTest());
  classes.push_back(makeFirstHourTest());
  classes.push_back(makeOutsideTest());
  classes.push_back(makeExportInputsTest());
  classes.push_back(makeKeepOutsideTest());
  classes.push_back(makeSwingTest());
  classes.push_back(makePresetsTest());
  classes.push_back(makeReferencesTest());
  classes.push_back(makeSymmetryTest());
  classes.push_back(makeSelectionTest());
  classes.push_back(makeGroupsTest());

  // The arguments that name a test function go to its class; the others (QTest's options and
  // their values, names no class has) to every class that runs, where QTest judges them.
  QStringList options;
  std::vector<QStringList> functions(classes.size());
  for (int i = 1; i < argc; ++i) {
    const QString argument = QString::fromLocal8Bit(argv[i]);
    const auto owner = std::find_if(classes.begin(), classes.end(), [&](const auto& c) {
      return !argument.startsWith('-') && declares(*c, argument);
    });
    if (owner == classes.end())
      options << argument;
    else
      functions[static_cast<std::size_t>(owner - classes.begin())] << argument;
  }
  // QTest lists one class's functions and exits: the suite lists all of them itself.
  if (options.contains("-functions")) {
    for (const auto& c : classes) {
      const QMetaObject* meta = c->metaObject();
      for (int i = meta->methodOffset(); i < meta->methodCount(); ++i) {
        const QMetaMethod method = meta->method(i);
        if (method.methodType() == QMetaMethod::Slot && method.access() == QMetaMethod::Private)
          std::printf("%s\n", method.methodSignature().constData());
      }
    }
    return 0;
  }
  const bool all = std::all_of(functions.begin(), functions.end(),
                               [](const QStringList& names) { return names.isEmpty(); });
  int failed = 0;
  for (std::size_t k = 0; k < classes.size(); ++k) {
    if (!all && functions[k].isEmpty()) continue;
    const QStringList arguments =
        QStringList(QString::fromLocal8Bit(argv[0])) + options + functions[k];
    failed += QTest::qExec(classes[k].get(), arguments);
  }
  // QTest's exit status: the number of failed tests, at most 127.
  return std::min(failed, 127);
}
