// The recent robots and runs: newest first, each once, at most RecentFiles::kMost, the menu
// showing whole paths, and kept for the next session.
#include <gtest/gtest.h>

#include <QAction>
#include <QDir>
#include <QMenu>
#include <QSettings>
#include <QSignalSpy>

#include "workbench/recent_files.h"

namespace leggen::ui {
namespace {

TEST(RecentFilesTest, NewestFirstEachOnceWholePathsKeptForTheNextSession) {
  QSettings().clear();
  QMenu menu;
  {
    RecentFiles recent(&menu);
    EXPECT_FALSE(menu.isEnabled());  // nothing yet
    for (int i = 0; i < RecentFiles::kMost + 2; ++i)
      recent.addRobot(QStringLiteral("/robots/r%1.json").arg(i));
    recent.addRobot("/robots/r3.json");  // again: it moves to the top, once
    ASSERT_EQ(recent.robots().size(), RecentFiles::kMost);
    EXPECT_EQ(recent.robots().front(), "/robots/r3.json");
    EXPECT_EQ(recent.robots().at(1), QStringLiteral("/robots/r%1.json").arg(RecentFiles::kMost + 1));
    EXPECT_EQ(recent.robots().count("/robots/r3.json"), 1);
    EXPECT_FALSE(recent.robots().contains("/robots/r0.json"));  // the oldest went
    recent.addRun("/runs/a");
    recent.addRun("/runs/b");
    recent.addRun("/runs/a");
    EXPECT_EQ(recent.runs(), (QStringList{"/runs/a", "/runs/b"}));
  }
  // The next session: the same lists, the menu's entries the whole paths; picking one says which.
  RecentFiles next(&menu);
  ASSERT_EQ(menu.actions().size(), RecentFiles::kMost);
  EXPECT_EQ(menu.actions().front()->text(), QDir::toNativeSeparators("/robots/r3.json"));
  EXPECT_TRUE(menu.isEnabled());
  EXPECT_EQ(next.runs(), (QStringList{"/runs/a", "/runs/b"}));
  QSignalSpy chosen(&next, &RecentFiles::robotChosen);
  menu.actions().at(1)->trigger();
  ASSERT_EQ(chosen.count(), 1);
  EXPECT_EQ(chosen.at(0).at(0).toString(), QStringLiteral("/robots/r%1.json").arg(RecentFiles::kMost + 1));
  QSettings().clear();
}

}  // namespace
}  // namespace leggen::ui
