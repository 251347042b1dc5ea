#include "progress.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QProgressDialog>
#include <QThread>

#include <atomic>
#include <exception>
#include <memory>
#include <thread>

namespace tuft::modeler {

namespace {
// Operations shorter than this show no dialog.
constexpr int kDialogDelayMs = 500;
} // namespace

void runWithProgress(QWidget* parent, const QString& label, const std::function<void()>& work) {
  std::atomic<bool> done{false};
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      error = std::current_exception();
    }
    done = true;
  });

  std::unique_ptr<QProgressDialog> dialog;
  QElapsedTimer clock;
  clock.start();
  while (!done) {
    if (!dialog && clock.elapsed() >= kDialogDelayMs) {
      dialog = std::make_unique<QProgressDialog>(label, QString(), 0, 0, parent);
      dialog->setWindowModality(Qt::WindowModal);
      dialog->setMinimumDuration(0);
      dialog->setCancelButton(nullptr);
      dialog->show();
    }
    // Until the modal dialog is up, no clicks or keys: they would start a second operation
    // in the middle of this one.
    QApplication::processEvents(dialog ? QEventLoop::AllEvents : QEventLoop::ExcludeUserInputEvents,
                                20);
    if (!done) QThread::msleep(5);
  }
  worker.join();
  if (dialog) dialog->close();
  if (error) std::rethrow_exception(error);
}

} // namespace tuft::modeler
