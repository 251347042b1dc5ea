//! tuft-modeler [PROJECT]: the desktop modeler. Without a project it opens the bundled
//! sample hairstyle (data/samples/anime-bob.tuft.json) when there is one, else an empty
//! project on the builtin mannequin head.

#include "mainwindow.h"

#include "tuft/vtk/head_io.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

#include <QVTKOpenGLNativeWidget.h>

int main(int argc, char* argv[]) {
  QElapsedTimer clock;
  clock.start();
  // Before the QApplication: every OpenGL context Qt makes must suit VTK.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("tuft");
  QApplication::setApplicationName("tuft-modeler");
  QApplication::setApplicationVersion(TUFT_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription(
      "A modeler for non-photorealistic 3D hair made of tufts: draw tufts on a head, shape "
      "them, fill between them, save and export.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("project", "The hairstyle to open (*.tuft.json).", "[PROJECT]");
  const QCommandLineOption timing("timing", "Print timings (first frame, each rebuild) to stderr.");
  const QCommandLineOption noRecovery("no-recovery", "Write no recovery file and offer none.");
  const QCommandLineOption quitAfterFirstFrame(
      "quit-after-first-frame", "Quit once the first frame is drawn (with --timing: a start-up "
                                "benchmark).");
  parser.addOption(timing);
  parser.addOption(noRecovery);
  parser.addOption(quitAfterFirstFrame);
  parser.process(app);

  tuft::modeler::MainWindowOptions options;
  options.timing = parser.isSet(timing);
  options.autosave = !parser.isSet(noRecovery);
  tuft::modeler::MainWindow window(options);
  window.view()->setStartTime(clock.msecsSinceReference());

  const QStringList arguments = parser.positionalArguments();
  bool opened = false;
  if (!arguments.isEmpty()) {
    opened = window.openProject(arguments.front());
  } else {
    const QString sample =
        QString::fromStdString(tuft::vtk::dataDirectory() + "/samples/anime-bob.tuft.json");
    if (QFileInfo::exists(sample)) opened = window.openProject(sample);
  }
  if (!opened) window.newProject();
  window.show();
  if (parser.isSet(quitAfterFirstFrame)) {
    QObject::connect(window.view(), &tuft::modeler::HairView::firstFrame, &app,
                     [] { QTimer::singleShot(0, qApp, &QApplication::quit); });
  } else if (options.autosave) {
    // After the window is up, so that the question has a parent to sit on.
    QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
  }
  return app.exec();
}
