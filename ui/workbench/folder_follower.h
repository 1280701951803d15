// Follows run and batch folders that another process is still writing (a `leggen-cli batch` on
// this machine, a cluster job on a shared disk): the folders are watched, not polled. Every file
// a run writes at the end of a generation is replaced atomically (a new file renamed into the
// folder), and a new run or experiment is a new folder, so watching the folders themselves sees
// every generation land; a burst of changes is reported once, a moment after it ends. A network
// file system may not pass on what other hosts write: there, a look at the folders' files every
// few seconds (the times and sizes of each run's checkpoint and champion, no file read) sees the
// same. A folder is followed until it is finished, or until unfollow().
#pragma once

#include <QHash>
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
  /// How often the folders' files are looked at besides the notifications (ms; 0: never), and
  /// whether the notifications are used (tests of a file system without them).
  void setLookInterval(int ms);
  void setNotifications(bool on) { m_notifications = on; }

 signals:
  /// `dir`, a followed folder, changed: it holds new generations, runs or files. `finished`: it
  /// is finished now, and no longer followed.
  void changed(const QString& dir, bool finished);

 private:
  void watchFoldersOf(const QString& dir);
  void report();
  void look();
  static bool isFinished(const QString& dir);
  /// The times and sizes of what a run writes at each generation, of every run in `dir`.
  static QString stateOf(const QString& dir);

  QFileSystemWatcher* m_watcher;
  QTimer* m_pause;
  QTimer* m_look;
  bool m_notifications = true;
  QHash<QString, QString> m_state;  // stateOf each followed folder, at the last look
  QSet<QString> m_followed;         // the folders opened (runs and batches), absolute
  QSet<QString> m_changed;          // followed folders with changes not yet reported
};

}  // namespace leggen::ui
