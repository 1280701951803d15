// The arrangement of a main window's docks and tool bars: the default one, kept when the window
// is built, to go back to (View → Reset layout), and the viewport given the whole window (View →
// Maximise viewport): every dock and tool bar hidden, and the arrangement before it restored when
// it ends.
#pragma once

#include <QByteArray>
#include <QObject>

class QMainWindow;

namespace leggen::ui {

class DockLayout : public QObject {
  Q_OBJECT

 public:
  /// `version` is the one the window's saved states use.
  DockLayout(QMainWindow* window, int version);

  /// Keeps the window's arrangement now as the default (call once its docks are placed).
  void keepDefault();
  /// Back to the default: every dock and tool bar shown and docked where it was at first (a
  /// maximised viewport ends first).
  void reset();

  void setViewportMaximised(bool on);
  bool viewportMaximised() const { return m_maximised; }

 signals:
  void viewportMaximisedChanged(bool on);

 private:
  QMainWindow* m_window;
  int m_version;
  QByteArray m_default;
  QByteArray m_beforeMaximised;  // (a state, not a list of what was shown: tabs, sizes and
                                 // floating docks come back as they were)
  bool m_maximised = false;
};

}  // namespace leggen::ui
