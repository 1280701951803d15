#include "workbench/shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <map>

namespace leggen::ui {
namespace {

// "&Open robot…" as shown in a menu: "Open robot…" ("&&" is a written "&").
QString plainText(const QString& text) {
  QString out;
  for (qsizetype i = 0; i < text.size(); ++i) {
    if (text[i] == '&' && i + 1 < text.size()) ++i;
    out += text[i];
  }
  return out;
}

void collectMenu(QMenu* menu, const QString& path, QList<QAction*>* out, std::map<QAction*, QString>* where) {
  for (QAction* a : menu->actions()) {
    if (a->menu()) {
      collectMenu(a->menu(), path + " › " + plainText(a->text()), out, where);
    } else if (!a->shortcuts().isEmpty() && !where->count(a)) {
      out->append(a);
      (*where)[a] = path;
    }
  }
}

// Actions in menu order, with the menu each is in.
QList<QAction*> collect(QWidget* window, std::map<QAction*, QString>* where) {
  QList<QAction*> out;
  if (auto* main = qobject_cast<QMainWindow*>(window))
    for (QAction* top : main->menuBar()->actions())
      if (top->menu()) collectMenu(top->menu(), plainText(top->text()), &out, where);
  // (An action of a panel names where its key works in its kShortcutPlace property.)
  for (QAction* a : window->findChildren<QAction*>())
    if (!a->shortcuts().isEmpty() && !where->count(a)) {
      out.append(a);
      (*where)[a] = a->property(ShortcutsDialog::kShortcutPlace).toString();
    }
  return out;
}

}  // namespace

QList<QAction*> actionsWithShortcuts(QWidget* window) {
  std::map<QAction*, QString> where;
  return collect(window, &where);
}

ShortcutsDialog::ShortcutsDialog(QWidget* window) : QDialog(window), m_list(new QTreeWidget) {
  setObjectName("shortcutsDialog");
  setWindowTitle(tr("Keyboard shortcuts"));
  m_list->setObjectName("shortcutList");
  m_list->setColumnCount(3);
  m_list->setHeaderLabels({tr("Action"), tr("Keys"), tr("Menu or place")});
  m_list->setRootIsDecorated(false);
  m_list->setAlternatingRowColors(true);
  std::map<QAction*, QString> where;
  for (QAction* a : collect(window, &where)) {
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText);
    auto* item = new QTreeWidgetItem(m_list, {plainText(a->text()), keys.join(tr(" or ")), where[a]});
    item->setData(0, kActionRole, QVariant::fromValue(static_cast<QObject*>(a)));
    item->setToolTip(0, a->toolTip());
  }
  m_list->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(m_list);
  layout->addWidget(buttons);
  resize(560, 420);
}

}  // namespace leggen::ui
