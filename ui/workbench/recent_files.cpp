#include "workbench/recent_files.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace leggen::ui {
namespace {

// `list` with `entry` first, once, and at most `most` long.
QStringList withFirst(QStringList list, const QString& entry, int most) {
  list.removeAll(entry);
  list.prepend(entry);
  return list.mid(0, most);
}

}  // namespace

RecentFiles::RecentFiles(QMenu* robotsMenu, QObject* parent)
    : QObject(parent), m_menu(robotsMenu), m_robots(QSettings().value("recent/robots").toStringList()) {
  rebuildMenu();
}

void RecentFiles::addRobot(const QString& path) {
  m_robots = withFirst(m_robots, QFileInfo(path).absoluteFilePath(), kMost);
  QSettings().setValue("recent/robots", m_robots);
  rebuildMenu();
}

void RecentFiles::addRun(const QString& dir) {
  QSettings settings;
  settings.setValue("recent/runs", withFirst(settings.value("recent/runs").toStringList(), dir, kMost));
}

QStringList RecentFiles::runs() const { return QSettings().value("recent/runs").toStringList(); }

void RecentFiles::rebuildMenu() {
  m_menu->clear();
  for (const QString& path : m_robots)
    m_menu->addAction(QDir::toNativeSeparators(path), this, [this, path] { emit robotChosen(path); })
        ->setToolTip(path);
  m_menu->setEnabled(!m_robots.isEmpty());
}

}  // namespace leggen::ui
