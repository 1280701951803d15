// Help → Keyboard shortcuts: every action of the window that has a shortcut, with its keys, read
// from the actions themselves when the dialog opens (so the list cannot drift from the keys).
#pragma once

#include <QDialog>
#include <QList>

class QAction;
class QTreeWidget;

namespace leggen::ui {

/// The actions under `window` with at least one shortcut, each once: first those of its menus in
/// menu order, then the rest (the window's own, e.g. Space for the replay).
QList<QAction*> actionsWithShortcuts(QWidget* window);

class ShortcutsDialog : public QDialog {
  Q_OBJECT

 public:
  /// Role of the first column that holds the row's QAction* (as a QObject*).
  static constexpr int kActionRole = Qt::UserRole + 1;
  /// The property of an action outside the menus that says where its key works (e.g. "Runs
  /// panel"), shown in the third column.
  static constexpr const char* kShortcutPlace = "shortcutPlace";

  explicit ShortcutsDialog(QWidget* window);
  QTreeWidget* list() { return m_list; }

 private:
  QTreeWidget* m_list;
};

}  // namespace leggen::ui
