#include "workbench/dock_layout.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QToolBar>

namespace leggen::ui {

DockLayout::DockLayout(QMainWindow* window, int version)
    : QObject(window), m_window(window), m_version(version) {}

void DockLayout::keepDefault() { m_default = m_window->saveState(m_version); }

void DockLayout::reset() {
  setViewportMaximised(false);
  m_window->restoreState(m_default, m_version);
}

void DockLayout::setViewportMaximised(bool on) {
  if (on == m_maximised) return;
  m_maximised = on;
  if (on) {
    m_beforeMaximised = m_window->saveState(m_version);
    for (QDockWidget* d : m_window->findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) d->hide();
    for (QToolBar* t : m_window->findChildren<QToolBar*>(Qt::FindDirectChildrenOnly)) t->hide();
  } else {
    m_window->restoreState(m_beforeMaximised, m_version);
  }
  emit viewportMaximisedChanged(on);
}

}  // namespace leggen::ui
