// Follows run and batch folders that another process is still writing (a `leggen-cli batch` on
// this machine, a cluster job on a shared disk): the folders are watched, not polled. Every file
// a run writes at the end of a generation is replaced atomically (a new file renamed into the
// folder), and a new run or experiment is a new folder, so watching the folders themselves sees
// every generation land; a burst of changes is reported once, a moment after it ends. A folder is
// followed until it is finished, or until unfollow().
#pragma once

#include <QObject>
#include <QSet>
#include <QString>

class QFileSystemWatcher;
class QTimer;

namespace leggen::ui {

class FolderFollower : public QObject {
  Q_OBJECT

 public:
  explicit FolderFollower(QObject* parent = nullptr);

  /// Follows `dir` (a run or batch folder) unless it is finished already; returns whether it does.
  bool follow(const QString& dir);
  void unfollow(const QString& dir);
  QStringList followed() const;
  /// How long after the last change a folder is reported (ms).
  void setPause(int ms);

 signals:
  /// `dir`, a followed folder, changed: it holds new generations, runs or files. `finished`: it
  /// is finished now, and no longer followed.
  void changed(const QString& dir, bool finished);

 private:
  void watchFoldersOf(const QString& dir);
  void report();
  static bool isFinished(const QString& dir);

  QFileSystemWatcher* m_watcher;
  QTimer* m_pause;
  QSet<QString> m_followed;  // the folders opened (runs and batches), absolute
  QSet<QString> m_changed;   // followed folders with changes not yet reported
};

}  // namespace leggen::ui
