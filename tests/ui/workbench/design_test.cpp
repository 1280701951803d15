// Co-design in the workbench: the Robot panel switches a dimension to a range [min, max] and back
// through the document's undo stack, shows the engine's problems of a range at its row, saves and
// reopens the design section, and the design preview ghosts the smallest and largest designs
// exactly when there are ranges. Offscreen by default; the picture checks and the screenshot
// need OpenGL (QT_QPA_PLATFORM=xcb under xvfb-run; LEGGEN_SCREENSHOT_DIR=DIR saves the window).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGuiApplication>
#include <QMenu>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <algorithm>
#include <cstdlib>

#include "leggen/robot/robot_design.h"
#include "leggen/robot/robot_model.h"
#include "test_support.h"
#include "viewport/design_ghosts.h"
#include "viewport/viewport_panel.h"
#include "viewport/viewport_widget.h"
#include "workbench/main_window.h"
#include "workbench/robot_panel.h"
#include "workbench/robot_presets.h"

namespace leggen::ui {
namespace {

using ::testing::HasSubstr;

std::vector<DesignRange> rangesOf(const RobotSpec& spec) { return spec.design.ranges; }

bool sameRanges(const std::vector<DesignRange>& a, const std::vector<DesignRange>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].dimension != b[i].dimension || a[i].range != b[i].range) return false;
  return true;
}

class DesignTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(m_tmp.isValid());
    QSettings().clear();
    m_window = std::make_unique<MainWindow>();
    m_window->setAskOnClose(false);
  }

  RobotPanel* panel() { return m_window->robotPanel(); }
  const RobotSpec& spec() { return m_window->document()->spec(); }
  // The switch of dimension `key`: an action of its row's ↔ button (the button itself for a row
  // of one dimension, its menu for a row of several).
  QAction* rangeSwitch(const std::string& key) {
    auto* action = panel()->findChild<QAction*>(QString::fromStdString("range:" + key));
    EXPECT_NE(action, nullptr) << key;
    return action;
  }
  QDoubleSpinBox* rangeEnd(const std::string& key, const char* end) {
    auto* spin = panel()->findChild<QDoubleSpinBox*>(QString::fromStdString("range:" + key + ":" + end));
    EXPECT_NE(spin, nullptr) << key << " " << end;
    return spin;
  }
  void loadPreset(const QString& name) { m_window->document()->reset(robotPreset(name), {}); }

  QTemporaryDir m_tmp;
  std::unique_ptr<MainWindow> m_window;
};

TEST_F(DesignTest, EveryDimensionTheEngineCanDesignHasASwitch) {
  for (const QString& preset : {QStringLiteral("TetraL3J"), QStringLiteral("HexaL2J")}) {
    loadPreset(preset);
    for (const DesignDimension& d : designDimensions(spec())) {
      QAction* action = rangeSwitch(d.key);
      ASSERT_NE(action, nullptr);
      EXPECT_TRUE(action->isEnabled()) << d.key;
      EXPECT_FALSE(action->isChecked()) << d.key;
      EXPECT_TRUE(action->isVisible()) << d.key;
    }
  }
  // HexaL2J has no paw: its paw's switches are off, as its paw's boxes are; its fourth pair's is
  // not there.
  EXPECT_FALSE(rangeSwitch("legs.paw.size.y")->isEnabled());
  EXPECT_FALSE(panel()->findChild<QToolButton*>("rangeButton:legs.paw.size")->isEnabled());
  EXPECT_FALSE(rangeSwitch("legs.attach_x[3]")->isVisible());
  EXPECT_TRUE(rangeSwitch("legs.attach_x[2]")->isVisible());
  // A row of one dimension switches it at a click; a row of three opens the menu of its axes.
  auto* torque = panel()->findChild<QToolButton*>("rangeButton:motors.max_torque");
  ASSERT_NE(torque, nullptr);
  EXPECT_EQ(torque->defaultAction(), rangeSwitch("motors.max_torque"));
  auto* thigh = panel()->findChild<QToolButton*>("rangeButton:legs.thigh.size");
  ASSERT_NE(thigh, nullptr);
  ASSERT_NE(thigh->menu(), nullptr);
  EXPECT_EQ(thigh->menu()->actions().size(), 3);
  // A fixed robot: no masses choice, and the summary says so.
  EXPECT_THAT(panel()->designSummary().toStdString(), HasSubstr("no design genes"));
  EXPECT_TRUE(panel()->findChild<QComboBox*>("design.masses")->isHidden() ||
              !panel()->findChild<QComboBox*>("design.masses")->isVisibleTo(panel()));
}

// At 1280 x 800 the Robot panel fits its dock for any leg count: every ↔ button is inside the
// scroll area's view (no scrolling sideways), and each hip x box is as wide as its text needs.
// Four hip boxes on one line had widened the whole form past the dock.
TEST_F(DesignTest, AtTheDefaultSizeEveryRowsRangeButtonIsInsideTheDockForAnyLegCount) {
  m_window->resize(1280, 800);
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  QDockWidget* dock = nullptr;
  for (QWidget* w = panel(); w && !dock; w = w->parentWidget()) dock = qobject_cast<QDockWidget*>(w);
  ASSERT_NE(dock, nullptr);
  dock->raise();
  auto* scroll = panel()->findChild<QScrollArea*>();
  ASSERT_NE(scroll, nullptr);
  for (int legs : {4, 6, 8}) {
    m_window->document()->edit("legs", [legs](RobotSpec& s) {
      s.legs.count = legs;
      s.legs.attachX.clear();
      for (int p = 0; p < legs / 2; ++p) s.legs.attachX.push_back(0.2 - 0.4 * p / (legs / 2 - 1));
    });
    ASSERT_TRUE(panel()->problems().empty()) << legs;
    QApplication::processEvents();  // the layout follows
    const int viewWidth = scroll->viewport()->width();
    int buttons = 0;
    for (QToolButton* button : panel()->findChildren<QToolButton*>()) {
      if (!button->objectName().startsWith("rangeButton:") || !button->isVisibleTo(panel())) continue;
      ++buttons;
      const int right = button->mapTo(scroll->viewport(), QPoint(button->width(), 0)).x();
      EXPECT_LE(right, viewWidth) << legs << " legs: " << button->objectName().toStdString();
    }
    EXPECT_GE(buttons, 8) << legs;
    for (int p = 0; p < legs / 2; ++p) {
      auto* spin = panel()->findChild<QDoubleSpinBox*>(QStringLiteral("legs.attach_x[%1]").arg(p));
      ASSERT_NE(spin, nullptr);
      EXPECT_TRUE(spin->isVisibleTo(panel()));
      EXPECT_GE(spin->width(), spin->sizeHint().width()) << legs << " legs, pair " << p;
    }
  }
}

// TetraL3J's thigh is 0.15 m long: ±20 % is [0.12, 0.18]; its motors' 12 N·m: [9.6, 14.4].
TEST_F(DesignTest, ASwitchPutsTheRangeAroundTheValueInTheSpecAndUndoTakesItAway) {
  ASSERT_EQ(spec().legs.thigh.size[1], 0.15);
  rangeSwitch("legs.thigh.size.y")->trigger();
  EXPECT_TRUE(sameRanges(rangesOf(spec()), {{"legs.thigh.size.y", {0.12, 0.18}}}));
  EXPECT_EQ(spec().legs.thigh.size[1], 0.15);  // the value stays: the nominal design
  EXPECT_TRUE(panel()->findChild<QToolButton*>("rangeButton:legs.thigh.size")->isChecked());
  EXPECT_TRUE(m_window->document()->isModified());
  EXPECT_TRUE(rangeSwitch("legs.thigh.size.y")->isChecked());
  EXPECT_EQ(rangeEnd("legs.thigh.size.y", "min")->value(), 0.12);
  EXPECT_EQ(rangeEnd("legs.thigh.size.y", "max")->value(), 0.18);
  EXPECT_TRUE(rangeEnd("legs.thigh.size.y", "min")->isVisibleTo(panel()));
  EXPECT_TRUE(panel()->findChild<QComboBox*>("design.masses")->isVisibleTo(panel()));
  EXPECT_THAT(panel()->designSummary().toStdString(), HasSubstr("1 design gene"));
  EXPECT_TRUE(panel()->problems().empty());

  rangeSwitch("motors.max_torque")->trigger();
  EXPECT_TRUE(sameRanges(rangesOf(spec()),
                         {{"legs.thigh.size.y", {0.12, 0.18}}, {"motors.max_torque", {9.6, 14.4}}}));
  EXPECT_THAT(panel()->designSummary().toStdString(), HasSubstr("2 design genes"));

  // Switching off removes exactly that range.
  rangeSwitch("legs.thigh.size.y")->trigger();
  EXPECT_TRUE(sameRanges(rangesOf(spec()), {{"motors.max_torque", {9.6, 14.4}}}));
  EXPECT_FALSE(rangeEnd("legs.thigh.size.y", "min")->isVisibleTo(panel()));

  // Undo, one switch at a time, and redo; each step named in words.
  QUndoStack* undo = m_window->document()->undoStack();
  EXPECT_EQ(undo->undoText(), "Fix thigh length (along the leg) at its value");
  EXPECT_EQ(undo->text(undo->index() - 2), "Make the motors' maximum torque a range");
  undo->undo();
  EXPECT_TRUE(sameRanges(rangesOf(spec()),
                         {{"legs.thigh.size.y", {0.12, 0.18}}, {"motors.max_torque", {9.6, 14.4}}}));
  EXPECT_TRUE(rangeSwitch("legs.thigh.size.y")->isChecked());
  undo->undo();
  undo->undo();
  EXPECT_TRUE(spec().design.ranges.empty());
  EXPECT_FALSE(panel()->findChild<QToolButton*>("rangeButton:legs.thigh.size")->isChecked());
  EXPECT_FALSE(rangeSwitch("legs.thigh.size.y")->isChecked());
  EXPECT_FALSE(m_window->document()->isModified());
  undo->redo();
  EXPECT_TRUE(sameRanges(rangesOf(spec()), {{"legs.thigh.size.y", {0.12, 0.18}}}));

  // The ends are edited in their boxes; typing into one is one undo step.
  rangeEnd("legs.thigh.size.y", "max")->setValue(0.2);
  rangeEnd("legs.thigh.size.y", "max")->setValue(0.21);
  EXPECT_EQ(undo->undoText(), "Change the range of thigh length (along the leg)");
  EXPECT_TRUE(sameRanges(rangesOf(spec()), {{"legs.thigh.size.y", {0.12, 0.21}}}));
  undo->undo();
  EXPECT_TRUE(sameRanges(rangesOf(spec()), {{"legs.thigh.size.y", {0.12, 0.18}}}));

  // The masses rule is a choice of the document too.
  auto* masses = panel()->findChild<QComboBox*>("design.masses");
  ASSERT_EQ(masses->currentText(), "density");
  masses->setCurrentIndex(1);
  EXPECT_EQ(spec().design.masses, DesignMasses::Fixed);
  undo->undo();
  EXPECT_EQ(spec().design.masses, DesignMasses::Density);
  EXPECT_EQ(masses->currentIndex(), 0);
}

// The starting range keeps the engine's rules: a hip at the body's centre gets ±20 % of the half
// length (HexaL3J: 0.8 m, so ±0.08 m); a hip whose ±20 % would leave the shortest body is
// narrowed, halving its reach, until it stays on it.
TEST_F(DesignTest, AStartingRangeKeepsTheHipsOnTheBody) {
  loadPreset("HexaL3J");
  ASSERT_EQ(spec().legs.attachX[1], 0.0);
  rangeSwitch("legs.attach_x[1]")->trigger();
  EXPECT_TRUE(sameRanges(rangesOf(spec()), {{"legs.attach_x[1]", {-0.08, 0.08}}}));

  loadPreset("TetraL3J");
  // Body 0.45 m ±20 %: [0.36, 0.54]; the shortest body's half length is 0.18 m.
  rangeSwitch("body.size.x")->trigger();
  ASSERT_TRUE(sameRanges(rangesOf(spec()), {{"body.size.x", {0.36, 0.54}}}));
  // The front hip at 0.175 m: ±0.035 reaches 0.21, ±0.0175 0.193, ±0.00875 0.184 (off the body);
  // ±0.004375 gives [0.170625, 0.179375], outwards to the millimetre [0.17, 0.18]: on it.
  rangeSwitch("legs.attach_x[0]")->trigger();
  EXPECT_TRUE(
      sameRanges(rangesOf(spec()), {{"body.size.x", {0.36, 0.54}}, {"legs.attach_x[0]", {0.17, 0.18}}}));
  EXPECT_TRUE(panel()->problems().empty()) << panel()->problems().front().message.toStdString();
}

TEST_F(DesignTest, ARangeThatBreaksARuleShowsTheEnginesMessageAtItsRow) {
  rangeSwitch("legs.thigh.size.y")->trigger();
  EXPECT_TRUE(panel()->errorAt("legs.thigh.size").isEmpty());
  rangeEnd("legs.thigh.size.y", "min")->setValue(0.16);  // above the thigh's own 0.15 m
  const std::vector<InputProblem> expected = designProblems(spec(), "robot");
  ASSERT_EQ(expected.size(), 1u);
  EXPECT_EQ(expected[0].field, "design.ranges[0]");
  EXPECT_THAT(panel()->errorAt("legs.thigh.size").toStdString(), HasSubstr(expected[0].message));
  EXPECT_THAT(expected[0].message, HasSubstr("must hold the robot's own legs.thigh.size.y (0.15 m)"));
  EXPECT_TRUE(panel()->errorAt("design").isEmpty());  // at the dimension's row, not the group's
  EXPECT_FALSE(m_window->startProblems().isEmpty());
  // The range's ends are marked, not the value.
  EXPECT_FALSE(rangeEnd("legs.thigh.size.y", "min")->styleSheet().isEmpty());
  EXPECT_TRUE(panel()->findChild<QDoubleSpinBox*>("legs.thigh.size[1]")->styleSheet().isEmpty());
  m_window->document()->undoStack()->undo();
  EXPECT_TRUE(panel()->errorAt("legs.thigh.size").isEmpty());
  EXPECT_TRUE(m_window->startProblems().isEmpty());

  // A rule across the design ("design": a hip off the shortest body) goes to the hip's row.
  rangeSwitch("legs.attach_x[0]")->trigger();
  rangeEnd("legs.attach_x[0]", "max")->setValue(0.3);  // the body is 0.45 m: half 0.225
  const std::vector<InputProblem> across = designProblems(spec(), "robot");
  ASSERT_FALSE(across.empty());
  EXPECT_EQ(across[0].field, "design");
  EXPECT_THAT(across[0].message, HasSubstr("legs.attach_x[0] can reach 0.3 m, off the shortest body"));
  EXPECT_THAT(panel()->errorAt("legs.attach_x").toStdString(), HasSubstr(across[0].message));
}

// Dimensions that go with the leg count or the paw take their ranges with them.
TEST_F(DesignTest, ARangeOfAPartThatGoesGoesWithIt) {
  rangeSwitch("legs.paw.size.y")->trigger();
  rangeSwitch("legs.thigh.size.y")->trigger();
  ASSERT_EQ(spec().design.ranges.size(), 2u);
  auto* pawMode = panel()->findChild<QComboBox*>("legs.paw_mode");
  pawMode->setCurrentIndex(1);  // no paw
  EXPECT_TRUE(sameRanges(rangesOf(spec()), {{"legs.thigh.size.y", {0.12, 0.18}}}));
  EXPECT_TRUE(panel()->problems().empty());
  m_window->document()->undoStack()->undo();
  EXPECT_EQ(spec().design.ranges.size(), 2u);
}

TEST_F(DesignTest, SavingAndReopeningARobotWithRangesGivesTheSameSpec) {
  rangeSwitch("legs.shin.size.y")->trigger();
  rangeSwitch("motors.max_speed")->trigger();
  panel()->findChild<QComboBox*>("design.masses")->setCurrentIndex(1);
  const RobotSpec saved = spec();
  const QString path = m_tmp.filePath("designed.json");
  QString error;
  ASSERT_TRUE(m_window->document()->save(path, &error)) << error.toStdString();
  const std::string text = testing::readFile(path.toStdString());
  EXPECT_THAT(text, HasSubstr("\"design\""));
  EXPECT_THAT(text, HasSubstr("\"fixed\""));

  MainWindow other;
  other.setAskOnClose(false);
  ASSERT_TRUE(other.document()->load(path, &error)) << error.toStdString();
  EXPECT_EQ(robotToJsonText(other.document()->spec()), robotToJsonText(saved));
  EXPECT_TRUE(sameRanges(other.document()->spec().design.ranges, saved.design.ranges));
  RobotPanel* reopened = other.robotPanel();
  auto* toggle = reopened->findChild<QAction*>("range:legs.shin.size.y");
  ASSERT_NE(toggle, nullptr);
  EXPECT_TRUE(toggle->isChecked());
  EXPECT_EQ(reopened->findChild<QDoubleSpinBox*>("range:motors.max_speed:min")->value(), 4.8);
  EXPECT_EQ(reopened->findChild<QDoubleSpinBox*>("range:motors.max_speed:max")->value(), 7.2);
  EXPECT_EQ(reopened->findChild<QComboBox*>("design.masses")->currentText(), "fixed");
  EXPECT_FALSE(reopened->findChild<QAction*>("range:legs.thigh.size.y")->isChecked());
}

// The ghosts are the engine's extremes at rest: part for part the sizes of designExtremes'
// robots (the thigh 0.12 and 0.18 m long), there exactly while the robot has ranges.
TEST_F(DesignTest, ThePreviewGhostsTheSmallestAndLargestDesignsExactlyWhenThereAreRanges) {
  ViewportPanel* preview = m_window->viewportPanel();
  EXPECT_TRUE(preview->designGhosts().empty());
  rangeSwitch("legs.thigh.size.y")->trigger();
  ASSERT_EQ(preview->designGhosts().size(), 2u);
  const auto extremes = designExtremes(spec());
  for (std::size_t k = 0; k < 2; ++k) {
    const GhostRobot& ghost = preview->designGhosts()[k];
    const RobotModel model = buildRobotModel(extremes[k], "test");
    const std::vector<RobotPart> parts = robotParts(model);
    ASSERT_EQ(ghost.parts.size(), parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) EXPECT_EQ(ghost.parts[i].size, parts[i].size) << i;
    ASSERT_EQ(ghost.frame.parts.size(), parts.size());
    EXPECT_EQ(ghost.frame.parts[0].p_W, restFrame(model).parts[0].p_W);  // standing where it starts
    EXPECT_EQ(ghost.parts[1].kind, PartKind::Thigh);
    EXPECT_EQ(ghost.parts[1].size[1], k == 0 ? 0.12 : 0.18);
  }
  EXPECT_EQ(preview->designGhosts()[0].label, "smallest design");
  EXPECT_EQ(preview->designGhosts()[1].label, "largest design");
  EXPECT_NE(preview->designGhosts()[0].tint, preview->designGhosts()[1].tint);

  rangeSwitch("legs.thigh.size.y")->trigger();
  EXPECT_TRUE(preview->designGhosts().empty());
  m_window->document()->undoStack()->undo();
  EXPECT_EQ(preview->designGhosts().size(), 2u);
}

// Pixels in the largest design's tint (its edges are drawn nearly opaque), the legend's corner
// (bottom left) left out: none without ranges.
int largestTintPixels(const QImage& image) {
  const QColor tint = largestDesignTint();
  const QRect legend(0, image.height() - 160, 360, 160);
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (!legend.contains(x, y) && std::abs(c.red() - tint.red()) < 30 &&
          std::abs(c.green() - tint.green()) < 40 && std::abs(c.blue() - tint.blue()) < 30)
        ++n;
    }
  return n;
}

// The body's orange, whatever its shading (as in viewport_gl_test).
bool isBodyColour(QRgb c) { return qRed(c) > 60 && qRed(c) > 1.3 * qGreen(c) && qGreen(c) > 1.5 * qBlue(c); }

int distance(QRgb a, const QColor& b) {
  return std::abs(qRed(a) - b.red()) + std::abs(qGreen(a) - b.green()) + std::abs(qBlue(a) - b.blue());
}

// Of the body's pixels in `without` (no ghosts), the share that `with` still shows nearer their
// own colour than either ghost's tint: what the ghosts leave of the solid robot.
double bodyKept(const QImage& without, const QImage& with) {
  int body = 0, kept = 0;
  for (int y = 0; y < without.height(); ++y)
    for (int x = 0; x < without.width(); ++x)
      if (isBodyColour(without.pixel(x, y))) {
        ++body;
        const QRgb c = with.pixel(x, y);
        if (distance(c, QColor(without.pixel(x, y))) <
            std::min(distance(c, smallestDesignTint()), distance(c, largestDesignTint())))
          ++kept;
      }
  return body > 500 ? static_cast<double>(kept) / body : 0.0;  // a body of too few pixels: fail
}

TEST_F(DesignTest, TheGhostsAreDrawnInTheViewportAndTheirLegendSaysWhichIsWhich) {
  if (!ViewportWidget::openGlProblem().isEmpty())
    GTEST_SKIP() << ViewportWidget::openGlProblem().toStdString();
  const QSize size = QGuiApplication::primaryScreen()->size();
  m_window->resize(size);
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  ViewportWidget* viewport = m_window->viewportPanel()->viewport();
  ASSERT_NE(viewport, nullptr);
  const auto shown = [&] {
    viewport->camera().setTarget({0.0f, 0.2f, 0.0f});
    viewport->camera().setView(-30.0f, 25.0f, 1.8f);
    return viewport->grabFramebuffer();
  };
  const QImage fixed = shown();
  EXPECT_EQ(largestTintPixels(fixed), 0);
  for (const char* key : {"body.size.x", "legs.thigh.size.y", "legs.shin.size.y"})
    rangeSwitch(key)->trigger();
  ASSERT_NE(viewport->view().ghosts, nullptr);
  EXPECT_EQ(viewport->view().ghosts->size(), 2u);
  const QImage designed = shown();
  EXPECT_GT(largestTintPixels(designed), 50);
  // The ghosts hide nothing of the robot: its body shows as much as without them (but for the
  // ghosts' thin edges across it).
  EXPECT_GT(bodyKept(fixed, designed), 0.9);
  viewport->resetView();

  // For looking at (LEGGEN_SCREENSHOT_DIR=DIR): the window with the ranges, the masses choice and
  // the ghosts (docs/screenshot-design-1280x800.png at 1280 × 800).
  const QString dir = qEnvironmentVariable("LEGGEN_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  m_window->findChild<QDockWidget*>("robotDock")->raise();
  if (auto* scroll = panel()->findChild<QScrollArea*>())
    scroll->ensureWidgetVisible(rangeEnd("legs.shin.size.y", "max"), 10, 60);
  QTest::qWait(300);  // time on purpose: the window repaints for the picture
  const QImage shot = m_window->screen()->grabWindow(m_window->winId()).toImage();
  ASSERT_TRUE(shot.save(QDir(dir).filePath(
      QStringLiteral("screenshot-design-%1x%2.png").arg(size.width()).arg(size.height()))));
}

}  // namespace
}  // namespace leggen::ui
