// Choosing a world in the workbench (under the offscreen platform): the Evolution panel's World
// choice lists the worlds of resources/worlds/ and opens a world file; a run started with one walks
// on it and records it as `leggen-cli evolve --world` does; a bad file is refused with its problem
// and changes nothing; the design preview stands where the walk starts on the world's terrain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "leggen/robot/robot_model.h"
#include "leggen/run/evolution_run.h"
#include "leggen/sim/start_height.h"
#include "test_support.h"
#include "viewport/viewport_panel.h"
#include "window_test_fixture.h"
#include "workbench/evolution_controller.h"
#include "workbench/evolution_panel.h"
#include "workbench/main_window.h"
#include "workbench/robot_presets.h"
#include "workbench/world_presets.h"

namespace leggen::ui {
namespace {

using ::testing::HasSubstr;

QString worldFile(const char* name) {
  return QString::fromStdString(testing::repoPath(std::string("resources/worlds/") + name + ".json"));
}

class WorkbenchWorldTest : public WindowTest {
 protected:
  void SetUp() override {
    WindowTest::SetUp();
    if (HasFatalFailure()) return;
    m_box = m_window->evolutionPanel()->findChild<QComboBox*>("world");
    ASSERT_NE(m_box, nullptr);
  }

  // Picks the World choice's item shown as `text`, as a click in its list does.
  void choose(const QString& text) {
    const int i = m_box->findText(text);
    ASSERT_GE(i, 0) << text.toStdString();
    m_box->setCurrentIndex(i);
    emit m_box->activated(i);
  }
  // Picks "Open world file…", answering the file dialog with `path`.
  void open(const QString& path) {
    m_window->evolutionPanel()->setWorldFileChooser([path] { return path; });
    choose(QStringLiteral("Open world file…"));
  }
  QString write(const char* name, const std::string& text) {
    const QString path = m_tmp.filePath(name);
    std::ofstream(path.toStdString()) << text;
    return path;
  }

  QComboBox* m_box = nullptr;
};

// The choice: the flat ground first (the default), every preset of resources/worlds/ but flat.json
// (the same walks) by its name, then "Open world file…".
TEST_F(WorkbenchWorldTest, TheWorldChoiceListsThePresetsAndStartsFlat) {
  QStringList texts;
  for (int i = 0; i < m_box->count(); ++i) texts << m_box->itemText(i);
  EXPECT_EQ(texts, QStringList({"flat ground", "low-friction patch", "obstacles", "perturbed", "rough 1 cm",
                                "rough perturbed", "slope down 5°", "slope up 5°", "steps 2 cm",
                                "Open world file…"}));
  EXPECT_EQ(m_box->currentIndex(), 0);
  EXPECT_TRUE(isFlat(m_window->evolutionPanel()->world()));
  EXPECT_TRUE(m_window->evolutionPanel()->worldFile().isEmpty());
  EXPECT_TRUE(m_window->evolutionPanel()->worldArguments().isEmpty());
  EXPECT_EQ(worldsDirectory(),
            QDir(QString::fromStdString(testing::repoPath("resources/worlds"))).canonicalPath());
  // Installed: <prefix>/bin/leggen finds <prefix>/share/leggen/resources/worlds.
  QTemporaryDir prefix;
  ASSERT_TRUE(QDir(prefix.path()).mkpath("bin") &&
              QDir(prefix.path()).mkpath("share/leggen/resources/worlds"));
  ASSERT_TRUE(QFile::copy(worldFile("flat"), prefix.filePath("share/leggen/resources/worlds/flat.json")));
  ASSERT_TRUE(
      QFile::copy(worldFile("steps_2cm"), prefix.filePath("share/leggen/resources/worlds/steps_2cm.json")));
  const std::vector<WorldPreset> installed = worldPresets(prefix.filePath("bin"));
  ASSERT_EQ(installed.size(), 2u);
  EXPECT_EQ(installed[0].name, "flat");
  EXPECT_EQ(installed[1].name, "steps_2cm");
  EXPECT_EQ(installed[1].title, "steps 2 cm");
  EXPECT_EQ(worldArgument(installed[1].file, prefix.filePath("bin")), "steps_2cm");
}

// A run started with a preset walks on it: its folder is byte for byte the one EvolutionRun makes
// with the preset's world (config.json records it whole, as `leggen-cli evolve --world` does).
TEST_F(WorkbenchWorldTest, ARunStartedOnAPresetRecordsItsWorld) {
  choose("steps 2 cm");
  EvolutionPanel* panel = m_window->evolutionPanel();
  EXPECT_EQ(panel->worldFile(), QFileInfo(worldFile("steps_2cm")).canonicalFilePath());
  EXPECT_EQ(panel->worldArguments(), "--world steps_2cm");
  EXPECT_THAT(m_box->toolTip().toStdString(), HasSubstr("leggen-cli evolve --world steps_2cm"));
  panel->findChild<QSpinBox*>("ga.population")->setValue(4);
  panel->findChild<QSpinBox*>("ga.generations")->setValue(1);
  panel->findChild<QDoubleSpinBox*>("walk.time")->setValue(1.0);
  panel->findChild<QDoubleSpinBox*>("verify.time_step")->setValue(0.0);  // off
  panel->findChild<QSpinBox*>("workers")->setValue(2);
  panel->findChild<QSpinBox*>("seed")->setValue(7);
  QSignalSpy ended(m_window->controller(), &EvolutionController::ended);
  ASSERT_TRUE(m_window->startRun()) << m_window->lastMessage().toStdString();
  ASSERT_TRUE(ended.wait(120000)) << m_window->lastMessage().toStdString();
  const QString dir = m_window->currentRunDir();

  // config.json's world is the file's, field for field.
  const auto config = nlohmann::json::parse(testing::readFile((dir + "/config.json").toStdString()));
  ASSERT_TRUE(config.contains("world"));
  const auto file = nlohmann::json::parse(testing::readFile(worldFile("steps_2cm").toStdString()));
  EXPECT_EQ(config.at("world").at("name"), file.at("name"));
  EXPECT_EQ(config.at("world").at("features"), file.at("features"));
  EXPECT_EQ(worldToJsonText(parseWorld(config.at("world").dump(), "config.json")),
            worldToJsonText(readWorldSpec(worldFile("steps_2cm").toStdString())));
  const auto champion = nlohmann::json::parse(testing::readFile((dir + "/champion.json").toStdString()));
  EXPECT_EQ(champion.at("world"), config.at("world"));

  RunConfig c;
  c.setup.robot = robotPreset("TetraL3J");
  c.setup.robotSource = "robots/tetra_l3j.json";
  c.setup.params = defaultParams();
  c.setup.params.optimizer.ga.population = 4;
  c.setup.params.optimizer.ga.generations = 1;
  c.setup.params.walk.time = 1.0;
  c.setup.params.verify.timeStep = 0.0;
  c.setup.world = readWorldSpec(worldFile("steps_2cm").toStdString());
  c.seed = 7;
  const std::string ref = m_tmp.filePath("reference").toStdString();
  auto run = EvolutionRun::create(ref, c);
  SerialEvaluator evaluator(c.setup);
  run->run(evaluator);
  for (const char* file : {"individuals.csv", "champion.json", "config.json"})
    EXPECT_EQ(testing::readFile((dir + "/" + file).toStdString()), testing::readFile(ref + "/" + file))
        << file;
}

// A bad world file is refused with InputError's message (the file and the field) in a message box;
// the world, the choice and the preview stay as they were.
TEST_F(WorkbenchWorldTest, ABadWorldFileIsRefusedAndChangesNothing) {
  choose("slope up 5°");
  const std::string before = worldToJsonText(m_window->evolutionPanel()->world());
  const QString file = m_window->evolutionPanel()->worldFile();
  const double bodyY = m_window->viewportPanel()->designFrame().parts.at(0).p_W[1];
  const QString bad = write("bad.json", R"({"schema": "leggen.world/1", "name": "too steep",
      "ground": {"kind": "slope", "angle_deg": 75}})");
  open(bad);
  auto* box = m_window->evolutionPanel()->findChild<QMessageBox*>("worldErrorBox");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  EXPECT_THAT(box->text().toStdString(), HasSubstr(bad.toStdString() + ": ground.angle_deg: must be within"));
  EXPECT_THAT(box->text().toStdString(), HasSubstr("slope up 5°"));
  box->close();
  EXPECT_EQ(worldToJsonText(m_window->evolutionPanel()->world()), before);
  EXPECT_EQ(m_window->evolutionPanel()->worldFile(), file);
  EXPECT_EQ(m_box->currentText(), "slope up 5°");
  EXPECT_EQ(m_box->findText("bad.json"), -1);
  EXPECT_EQ(m_window->viewportPanel()->designFrame().parts.at(0).p_W[1], bodyY);
  // Not JSON at all: the same.
  QString error;
  EXPECT_FALSE(m_window->evolutionPanel()->setWorldFile(write("broken.json", "{"), &error));
  EXPECT_THAT(error.toStdString(), HasSubstr("broken.json"));
  EXPECT_EQ(m_window->evolutionPanel()->worldFile(), file);
}

// A world file of one's own is listed by its file name, selected, and given to the command line
// by its path; the preview stands on its steps. TetraL3J by hand: 0.351 m high on the flat
// ground; a 2 cm step from x = 0.1 m lies under its footprint (x up to 0.225 + 0.08 m).
TEST_F(WorkbenchWorldTest, AWorldFileOfOnesOwnIsOpenedAndThePreviewStandsOnIt) {
  const QString mine = write("near_step.json", R"({"schema": "leggen.world/1", "name": "a step near",
      "features": [{"kind": "steps", "height": 0.02, "depth": 0.3, "start_x": 0.1, "count": 3}]})");
  open(mine);
  EXPECT_FALSE(m_window->evolutionPanel()->findChild<QMessageBox*>("worldErrorBox"));
  EXPECT_EQ(m_box->currentText(), "near_step.json");
  EXPECT_EQ(m_window->evolutionPanel()->world().name, "a step near");
  EXPECT_EQ(m_window->evolutionPanel()->worldArguments(), "--world " + QFileInfo(mine).absoluteFilePath());
  ViewportPanel* preview = m_window->viewportPanel();
  ASSERT_NE(preview->designTerrain(), nullptr);
  EXPECT_EQ(preview->designTerrain()->boxes().size(), 3u);
  const RobotModel model = buildRobotModel(robotPreset("TetraL3J"), "TetraL3J");
  const double body = preview->designFrame().parts.at(0).p_W[1];
  EXPECT_NEAR(body, 0.371, 1e-12);
  EXPECT_DOUBLE_EQ(body, walkStartHeight(model, m_window->evolutionPanel()->world()));

  // A slope: 0.305 · tan 5° higher; every part lifted alike, the endpoints with them.
  choose("slope up 5°");
  const double lift = 0.305 * std::tan(5.0 * std::numbers::pi / 180.0);
  const SceneFrame flat = restFrame(model);
  const SceneFrame& on = preview->designFrame();
  ASSERT_EQ(on.parts.size(), flat.parts.size());
  for (std::size_t i = 0; i < on.parts.size(); ++i)
    EXPECT_NEAR(on.parts[i].p_W[1], flat.parts[i].p_W[1] + lift, 1e-12);
  for (std::size_t l = 0; l < on.p_WEndpoint.size(); ++l)
    EXPECT_NEAR(on.p_WEndpoint[l][1], flat.p_WEndpoint[l][1] + lift, 1e-12);
  ASSERT_NE(preview->designTerrain(), nullptr);
  EXPECT_NEAR(preview->designTerrain()->groundNormal()[0], -std::sin(5.0 * std::numbers::pi / 180.0), 1e-12);
  // The file stays in the list; the flat ground takes the preview back down.
  EXPECT_GE(m_box->findText("near_step.json"), 0);
  choose("flat ground");
  EXPECT_EQ(preview->designTerrain(), nullptr);
  EXPECT_EQ(preview->designFrame().parts.at(0).p_W[1], flat.parts.at(0).p_W[1]);
  // An edit of the robot keeps the world under it.
  choose("steps 2 cm");
  RobotSpec longer = m_window->document()->spec();
  longer.body.size[0] = 1.2;  // the footprint now reaches x = 0.68 m, over the first step
  m_window->document()->replaceSpec(longer, "longer");
  EXPECT_NE(preview->designTerrain(), nullptr);
  EXPECT_DOUBLE_EQ(preview->designFrame().parts.at(0).p_W[1],
                   walkStartHeight(buildRobotModel(longer, "longer"), m_window->evolutionPanel()->world()));
  EXPECT_GT(preview->designFrame().parts.at(0).p_W[1],
            buildRobotModel(longer, "longer").standingHeight() + 0.001 + 0.019);
}

// The world is kept between sessions; one whose file no longer reads leaves the flat ground and
// the rest of the settings, and the status bar says why.
TEST_F(WorkbenchWorldTest, TheWorldIsKeptBetweenSessions) {
  const QString mine = write("mine.json", testing::readFile(worldFile("rough_1cm").toStdString()));
  open(mine);
  m_window->evolutionPanel()->findChild<QSpinBox*>("seed")->setValue(42);
  {
    QSettings settings;
    m_window->evolutionPanel()->saveSettings(settings);
  }
  m_window.reset();
  m_window = std::make_unique<MainWindow>();
  EXPECT_EQ(m_window->evolutionPanel()->worldFile(), QFileInfo(mine).absoluteFilePath());
  EXPECT_EQ(m_window->evolutionPanel()->world().name, "rough 1 cm");
  EXPECT_NE(m_window->viewportPanel()->designTerrain(), nullptr);
  {
    QSettings settings;
    m_window->evolutionPanel()->saveSettings(settings);
  }
  QFile::remove(mine);
  m_window.reset();
  m_window = std::make_unique<MainWindow>();
  EXPECT_TRUE(m_window->evolutionPanel()->worldFile().isEmpty());
  EXPECT_TRUE(isFlat(m_window->evolutionPanel()->world()));
  EXPECT_EQ(m_window->evolutionPanel()->seed(), 42u);
  EXPECT_THAT(m_window->statusBar()->currentMessage().toStdString(),
              HasSubstr("The last session's world was not loaded"));
  EXPECT_THAT(m_window->statusBar()->currentMessage().toStdString(), HasSubstr("mine.json"));
}

}  // namespace
}  // namespace leggen::ui
