// The robots and the runs opened lately, newest first, kept between sessions (QSettings): the
// robots as File → Open recent robot, each entry its full path; the runs listed again in the Runs
// panel when the window opens.
#pragma once

#include <QObject>
#include <QStringList>

class QMenu;

namespace leggen::ui {

class RecentFiles : public QObject {
  Q_OBJECT

 public:
  /// Fills `robotsMenu` with the recent robots (and keeps it up to date).
  explicit RecentFiles(QMenu* robotsMenu, QObject* parent = nullptr);

  /// Puts the file first (by absolute path; at most kMost are kept).
  void addRobot(const QString& path);
  void addRun(const QString& dir);
  QStringList robots() const { return m_robots; }
  QStringList runs() const;

  static constexpr int kMost = 8;

 signals:
  /// A recent robot was picked in the menu.
  void robotChosen(const QString& path);

 private:
  void rebuildMenu();

  QMenu* m_menu;
  QStringList m_robots;
};

}  // namespace leggen::ui
