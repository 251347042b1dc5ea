#include "recovery.h"

#include "tuft/atomic_file.h"

#include "tuft/error.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QUuid>

#include <algorithm>

namespace tuft::modeler {

namespace {

const char* const kPrefix = "session-";
const char* const kProjectSuffix = ".tuft.json";
const char* const kInfoSuffix = ".info.json";
const char* const kLockSuffix = ".lock";

QString basePath(const QString& folder, const QString& session) {
  return QDir(folder).filePath(kPrefix + session);
}

// The session name of a recovery project file, or an empty string.
QString sessionOf(const QString& fileName) {
  if (!fileName.startsWith(kPrefix) || !fileName.endsWith(kProjectSuffix)) return {};
  return fileName.mid(static_cast<int>(qstrlen(kPrefix)),
                      fileName.size() - static_cast<int>(qstrlen(kPrefix)) -
                          static_cast<int>(qstrlen(kProjectSuffix)));
}

} // namespace

Recovery::Recovery(const QString& folder) : folder_(folder) {
  if (folder_.isEmpty())
    folder_ = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery";
  QDir().mkpath(folder_);
  session_ = QUuid::createUuid().toString(QUuid::WithoutBraces);
  lock_ = std::make_unique<QLockFile>(basePath(folder_, session_) + kLockSuffix);
  lock_->setStaleLockTime(0);
  lock_->tryLock(0);
}

Recovery::~Recovery() = default;

QString Recovery::path() const {
  return basePath(folder_, session_) + kProjectSuffix;
}

void Recovery::write(const tuft::Project& project, const QString& originalPath) {
  std::string text;
  try {
    text = tuft::serializeProject(project);
  } catch (const tuft::Error&) {
    return;
  }
  // Through the one atomic writer: a recovery file is either the old one or the new one,
  // whenever the modeler is stopped. Writing one is best effort (the work is still in memory).
  const QByteArray info =
      QJsonDocument(QJsonObject{{"original", originalPath},
                                {"written", QDateTime::currentDateTime().toString(Qt::ISODate)}})
          .toJson();
  try {
    tuft::writeFileAtomically(path().toStdString(), text);
    tuft::writeFileAtomically(
        (basePath(folder_, session_) + kInfoSuffix).toStdString(),
        std::string_view(info.constData(), static_cast<std::size_t>(info.size())));
  } catch (const tuft::Error&) {
  }
}

void Recovery::discard() {
  QFile::remove(path());
  QFile::remove(basePath(folder_, session_) + kInfoSuffix);
}

std::vector<RecoveryFile> Recovery::orphans() const {
  std::vector<RecoveryFile> found;
  const QDir dir(folder_);
  const QStringList names =
      dir.entryList({QString(kPrefix) + "*" + kProjectSuffix}, QDir::Files, QDir::Time);
  for (const QString& name : names) {
    const QString session = sessionOf(name);
    if (session.isEmpty() || session == session_) continue;
    // A lock that can be taken belongs to nobody: that modeler is gone (QLockFile knows a
    // lock whose process died is stale).
    QLockFile lock(basePath(folder_, session) + kLockSuffix);
    if (!lock.tryLock(0)) continue;
    lock.unlock();
    RecoveryFile file;
    file.path = dir.filePath(name);
    file.written = QFileInfo(file.path).lastModified();
    QFile infoFile(basePath(folder_, session) + kInfoSuffix);
    if (infoFile.open(QIODevice::ReadOnly)) {
      const QJsonObject info = QJsonDocument::fromJson(infoFile.readAll()).object();
      file.originalPath = info["original"].toString();
      const QDateTime written = QDateTime::fromString(info["written"].toString(), Qt::ISODate);
      if (written.isValid()) file.written = written;
    }
    found.push_back(file);
  }
  std::sort(found.begin(), found.end(),
            [](const RecoveryFile& a, const RecoveryFile& b) { return a.written > b.written; });
  return found;
}

tuft::Project Recovery::read(const RecoveryFile& file) {
  return tuft::loadProject(file.path.toStdString());
}

void Recovery::remove(const RecoveryFile& file) {
  QString base = file.path;
  base.chop(static_cast<int>(qstrlen(kProjectSuffix)));
  QFile::remove(file.path);
  QFile::remove(base + kInfoSuffix);
  QFile::remove(base + kLockSuffix);
}

} // namespace tuft::modeler
