//! tuft-modeler [PROJECT]: the desktop modeler. Without a project it opens the bundled
//! sample hairstyle (data/samples/anime-bob.tuft.json) as an untitled copy when there is one,
//! else an empty project on the builtin mannequin head.

#include "hairview.h"
#include "mainwindow.h"
#include "swing.h"

#include "tuft/vtk/head_io.h"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QPixmap>
#include <QScreen>
#include <QSurfaceFormat>
#include <QTimer>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

namespace {

// Whether the command line asks only for the help or the version text (QCommandLineParser's
// own options), which needs no window.
bool asksForTextOnly(int argc, char* argv[]) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--") == 0) return false;
    for (const char* option : {"-h", "--help", "-?", "--help-all", "-v", "--version"})
      if (std::strcmp(argv[i], option) == 0) return true;
  }
  return false;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

// --orbit-benchmark: the camera turned as a drag turns it, with the level of detail and
// without (docs/performance.md, "Orbiting in the modeler").
void printOrbitBenchmark(tuft::modeler::HairView& view, int frames) {
  view.setLevelOfDetail(true);
  view.timeOrbit(2); // the coarse mesh made and uploaded, the shaders compiled
  const tuft::modeler::HairView::OrbitTiming on = view.timeOrbit(frames);
  view.setLevelOfDetail(false);
  const tuft::modeler::HairView::OrbitTiming off = view.timeOrbit(frames);
  view.setLevelOfDetail(true);
  const double onMs = median(on.frameMs), offMs = median(off.frameMs);
  std::fprintf(stderr,
               "tuft-modeler: orbit of %d frames, hair %lld triangles (coarse %lld), head %lld "
               "(coarse %lld): level of "
               "detail on: median %.1f ms (%.1f frames/s), %d coarse frames; off: median %.1f ms "
               "(%.1f frames/s), %d coarse frames; off / on %.2f\n",
               frames, static_cast<long long>(view.hairTriangles()),
               static_cast<long long>(view.coarseHairTriangles()),
               static_cast<long long>(view.headTriangles()),
               static_cast<long long>(view.coarseHeadTriangles()), onMs, 1000.0 / onMs,
               on.coarseFrames, offMs, 1000.0 / offMs, off.coarseFrames, offMs / onMs);
}

// --swing-benchmark: the Swing preview's frames as its timer makes them (one fixed step,
// the skinning, the upload, a render waited for), each part timed (docs/performance.md,
// "Swing in the modeler"). False when Swing cannot start.
bool printSwingBenchmark(tuft::modeler::MainWindow& window, int frames) {
  if (!window.setSwing(true)) return false;
  tuft::modeler::SwingPreview* swing = window.swing();
  tuft::modeler::HairView* view = window.view();
  swing->setTimerEnabled(false);
  for (int i = 0; i < 2; ++i) { // the posed polydata uploaded once, the shaders compiled
    swing->advance(1);
    view->render();
  }
  std::vector<double> total, simulate, pose, upload, render;
  for (int i = 0; i < frames; ++i) {
    QElapsedTimer clock;
    clock.start();
    swing->advance(1);
    const double made = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    view->render();
    view->renderWindow()->WaitForCompletion();
    total.push_back(static_cast<double>(clock.nsecsElapsed()) / 1e6);
    render.push_back(total.back() - made);
    simulate.push_back(swing->lastTiming().simulate);
    pose.push_back(swing->lastTiming().pose);
    upload.push_back(swing->lastTiming().upload);
  }
  std::size_t joints = 0;
  for (const tuft::SpringChain& chain : swing->simulation()->rig().chains)
    joints += chain.rest.size();
  const std::size_t chains = swing->simulation()->rig().chains.size();
  const double frameMs = median(total);
  std::fprintf(stderr,
               "tuft-modeler: swing of %d frames, %zu chains (%zu joints), hair %lld triangles: "
               "median frame %.1f ms (%.1f frames/s): simulation %.2f ms, skinning %.2f ms, "
               "upload %.2f ms, render %.1f ms\n",
               frames, chains, joints, static_cast<long long>(view->hairTriangles()), frameMs,
               1000.0 / frameMs, median(simulate), median(pose), median(upload), median(render));
  window.setSwing(false);
  return true;
}

} // namespace

int main(int argc, char* argv[]) {
  // --help and --version print and exit: Qt's offscreen platform serves them, so that they
  // work without an X display (the xcb platform would abort before printing anything).
  if (asksForTextOnly(argc, argv)) qputenv("QT_QPA_PLATFORM", "offscreen");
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
  const QCommandLineOption screenshot(
      "screenshot", "Save a picture of the whole window to FILE once it is drawn, then quit.",
      "FILE");
  const QCommandLineOption select(
      "select",
      "Select the tuft ID, or several tufts together with a comma-separated list of ids "
      "(3,4,7: the first one shown in the panels). A fill: --select-fill.",
      "ID");
  const QCommandLineOption selectFill("select-fill", "Select the fill ID.", "ID");
  const QCommandLineOption view("view",
                                "Start in the standard view NAME (front, back, left, "
                                "right, top, three-quarter).",
                                "NAME");
  const QCommandLineOption toon("toon", "Start with toon shading.");
  const QCommandLineOption draw("draw", "Start with the draw tool.");
  const QCommandLineOption symmetry("symmetry", "Start with Symmetry on (Edit > Symmetry).");
  const QCommandLineOption orbit(
      "orbit-benchmark",
      "Once the first frame is drawn, turn the camera for FRAMES frames as a camera drag does, "
      "with the level of detail and without it; print the frame times to stderr and quit.",
      "FRAMES");
  parser.addOption(timing);
  parser.addOption(noRecovery);
  parser.addOption(quitAfterFirstFrame);
  parser.addOption(screenshot);
  parser.addOption(select);
  parser.addOption(selectFill);
  parser.addOption(view);
  parser.addOption(toon);
  parser.addOption(draw);
  parser.addOption(symmetry);
  const QCommandLineOption swingBenchmark(
      "swing-benchmark",
      "Once the first frame is drawn, run the Swing preview for FRAMES frames; print the frame "
      "times to stderr and quit.",
      "FRAMES");
  parser.addOption(orbit);
  parser.addOption(swingBenchmark);
  parser.process(app);

  // A scripted run (a screenshot, a benchmark) asks nothing: an error is printed and ends it.
  const bool scripted = parser.isSet(screenshot) || parser.isSet(quitAfterFirstFrame) ||
                        parser.isSet(orbit) || parser.isSet(swingBenchmark);
  tuft::modeler::MainWindowOptions options;
  options.timing = parser.isSet(timing);
  options.autosave = !parser.isSet(noRecovery);
  options.interactive = !scripted;
  tuft::modeler::MainWindow window(options);
  window.view()->setStartTime(clock.msecsSinceReference());

  // Connected before the project is opened: its first frame may come at once.
  if (parser.isSet(screenshot)) {
    const QString file = parser.value(screenshot);
    QObject::connect(window.view(), &tuft::modeler::HairView::firstFrame, &window, [&window, file] {
      // Half a second for the panels to settle, then the window as the X server shows it:
      // the 3D view included, which a widget grab can miss.
      QTimer::singleShot(500, &window, [&window, file] {
        const QPixmap picture = window.screen()->grabWindow(window.winId());
        const bool saved = picture.save(file, "PNG");
        std::fprintf(stderr, saved ? "tuft-modeler: wrote %s\n" : "tuft-modeler: cannot write %s\n",
                     qPrintable(file));
        QApplication::exit(saved ? 0 : 1);
      });
    });
  } else if (parser.isSet(orbit)) {
    const int frames = std::max(2, parser.value(orbit).toInt());
    QObject::connect(window.view(), &tuft::modeler::HairView::firstFrame, &window,
                     [&window, frames] {
                       QTimer::singleShot(200, &window, [&window, frames] {
                         printOrbitBenchmark(*window.view(), frames);
                         QApplication::exit(0);
                       });
                     });
  } else if (parser.isSet(swingBenchmark)) {
    const int frames = std::max(2, parser.value(swingBenchmark).toInt());
    QObject::connect(window.view(), &tuft::modeler::HairView::firstFrame, &window,
                     [&window, frames] {
                       QTimer::singleShot(200, &window, [&window, frames] {
                         QApplication::exit(printSwingBenchmark(window, frames) ? 0 : 1);
                       });
                     });
  } else if (parser.isSet(quitAfterFirstFrame)) {
    QObject::connect(window.view(), &tuft::modeler::HairView::firstFrame, &app,
                     [] { QTimer::singleShot(0, qApp, &QApplication::quit); });
  }

  const QStringList arguments = parser.positionalArguments();
  bool opened = false;
  if (!arguments.isEmpty()) {
    opened = window.openProject(arguments.front());
    if (!opened && scripted) {
      std::fprintf(stderr, "tuft-modeler: %s\n", qPrintable(window.lastError()));
      return 2;
    }
  } else {
    const QString sample =
        QString::fromStdString(tuft::vtk::dataDirectory() + "/samples/anime-bob.tuft.json");
    if (QFileInfo::exists(sample)) opened = window.openProject(sample);
  }
  if (!opened) window.newProject();
  if (parser.isSet(view)) window.view()->setStandardView(parser.value(view).toStdString());
  if (parser.isSet(toon)) window.action("toon")->setChecked(true);
  if (parser.isSet(draw)) window.action("draw")->trigger();
  if (parser.isSet(symmetry)) window.action("symmetry")->setChecked(true);
  if (parser.isSet(select)) {
    const QStringList ids = parser.value(select).split(',', Qt::SkipEmptyParts);
    if (ids.size() == 1) {
      window.tools()->select({tuft::modeler::Selection::Kind::Tuft, ids.front().toInt()});
    } else if (ids.size() > 1) {
      // Several tufts selected together, the first one the primary one (the panels show it).
      std::vector<std::int32_t> tufts;
      for (const QString& id : ids) tufts.push_back(id.trimmed().toInt());
      window.tools()->selectTufts(tufts, tufts.front());
    }
  }
  if (parser.isSet(selectFill))
    window.tools()->select(
        {tuft::modeler::Selection::Kind::Fill, parser.value(selectFill).toInt()});
  window.show();
  if (options.autosave && !scripted) {
    // After the window is up, so that the question has a parent to sit on.
    QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
  }
  return app.exec();
}
