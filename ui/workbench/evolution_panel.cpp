#include "workbench/evolution_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QThread>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "leggen/common/error.h"
#include "leggen/ga/optimizer_settings.h"
#include "leggen/robot/param_catalog.h"
#include "leggen/run/run_estimate.h"
#include "workbench/form_panel.h"
#include "workbench/run_status_bar.h"
#include "workbench/world_presets.h"

namespace leggen::ui {
namespace {

const GaitMethod kMethods[] = {GaitMethod::Angles, GaitMethod::Locus, GaitMethod::Ellipse};
const GaitPattern kPatterns[] = {GaitPattern::Trot, GaitPattern::Walk};
// The World choice's items keep their file here; the last item opens a file instead.
constexpr int kWorldFileRole = Qt::UserRole + 2;
const QString kOpenWorldItem = QStringLiteral("open");

// A catalog bound as a spin box's limit, moved inward by `inward` for an open bound; a
// boundless side gets a large finite limit (a spin box needs one).
double spinBound(double bound, double inward) {
  constexpr double kLargest = 1e9;
  return std::clamp(bound, -kLargest, kLargest) + inward;
}

}  // namespace

EvolutionPanel::EvolutionPanel(QWidget* parent) : QWidget(parent) {
  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(6, 6, 6, 6);

  m_buttons = new QWidget;
  new QHBoxLayout(m_buttons);
  m_buttons->layout()->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_buttons);
  m_problems = new QLabel;
  m_problems->setObjectName("evolutionProblems");
  m_problems->setWordWrap(true);
  layout->addWidget(m_problems);

  // Helpers that bind an editor to a parameter of m_params. Range, unit and tooltip come from the
  // engine's parameter catalog; the panel adds only the label and the display precision.
  auto dbl = [this](const char* key, int decimals, double step, std::function<double&()> ref) {
    const ParamInfo& info = paramInfo(key);
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(key);
    const double tick = std::pow(10.0, -decimals);  // an open bound is kept out by one display step
    spin->setRange(spinBound(info.min, info.minOpen ? tick : 0.0),
                   spinBound(info.max, info.maxOpen ? -tick : 0.0));
    spin->setDecimals(decimals);
    spin->setSingleStep(step);
    if (!info.unit.empty()) spin->setSuffix(" " + QString::fromStdString(info.unit));
    spin->setToolTip(QString::fromStdString(info.help));
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, ref](double v) {
      ref() = v;
      changed();
    });
    m_refreshers.push_back([spin, ref] { spin->setValue(ref()); });
    m_editors.push_back(spin);
    return spin;
  };
  auto integer = [this](const char* key, std::function<int&()> ref) {
    const ParamInfo& info = paramInfo(key);
    auto* spin = new QSpinBox;
    spin->setObjectName(key);
    spin->setRange(static_cast<int>(spinBound(info.min, info.minOpen ? 1.0 : 0.0)),
                   static_cast<int>(spinBound(info.max, info.maxOpen ? -1.0 : 0.0)));
    spin->setToolTip(QString::fromStdString(info.help));
    connect(spin, &QSpinBox::valueChanged, this, [this, ref](int v) {
      ref() = v;
      changed();
    });
    m_refreshers.push_back([spin, ref] { spin->setValue(ref()); });
    m_editors.push_back(spin);
    return spin;
  };

  // A choice of one of two values of a parameter: `items` name them, first the one `isFirst` says.
  // `items`: a short name and a description for each.
  auto twoWay = [this](const char* key, const std::vector<std::pair<QString, QString>>& items,
                       std::function<bool()> isFirst, std::function<void(bool first)> set) {
    auto* box = new QComboBox;
    box->setObjectName(key);
    for (const auto& [name, description] : items) addChoice(box, name, description);
    box->setToolTip(QString::fromStdString(paramInfo(key).help));
    connect(box, &QComboBox::currentIndexChanged, this, [this, set](int i) {
      set(i == 0);
      changed();
    });
    m_refreshers.push_back([box, isFirst] { box->setCurrentIndex(isFirst() ? 0 : 1); });
    m_editors.push_back(box);
    return box;
  };

  QFormLayout* form = nullptr;
  // Optimizer.
  layout->addWidget(formGroup(tr("Optimizer"), &form));
  auto* kind = new QComboBox;
  kind->setObjectName("optimizer.kind");
  addChoice(kind, tr("Genetic algorithm"), tr("The paper's simple genetic algorithm"));
  addChoice(kind, tr("CMA-ES"), tr("CMA-ES, bounded to the genes' ranges"));
  addChoice(kind, tr("NSGA-II"), tr("NSGA-II: a front of walks trading distance against instability"));
  static constexpr OptimizerKind kKinds[] = {OptimizerKind::Ga, OptimizerKind::CmaEs, OptimizerKind::Nsga2};
  connect(kind, &QComboBox::currentIndexChanged, this, [this](int i) {
    m_params.optimizer.kind = kKinds[std::clamp(i, 0, 2)];
    changed();
  });
  m_refreshers.push_back([this, kind] {
    kind->setCurrentIndex(static_cast<int>(std::ranges::find(kKinds, m_params.optimizer.kind) - kKinds));
  });
  m_editors.push_back(kind);
  form->addRow(tr("Kind"), kind);
  auto& ga = m_params.optimizer.ga;
  form->addRow(tr("Population"), integer("ga.population", [&ga]() -> int& { return ga.population; }));
  form->addRow(tr("Generations"), integer("ga.generations", [&ga]() -> int& { return ga.generations; }));
  auto* crossover = dbl("ga.crossover", 3, 0.05, [&ga]() -> double& { return ga.crossover; });
  form->addRow(tr("Crossover p_c"), crossover);
  auto* mutation = dbl("ga.mutation", 3, 0.01, [&ga]() -> double& { return ga.mutation; });
  form->addRow(tr("Mutation p_m"), mutation);
  auto* elitism = new QCheckBox(tr("keep the previous best"));
  elitism->setObjectName("ga.elitism");
  elitism->setToolTip(QString::fromStdString(paramInfo("ga.elitism").help));
  connect(elitism, &QCheckBox::toggled, this, [this](bool on) {
    m_params.optimizer.ga.elitism = on;
    changed();
  });
  m_refreshers.push_back([this, elitism] { elitism->setChecked(m_params.optimizer.ga.elitism); });
  m_editors.push_back(elitism);
  form->addRow(tr("Elitism"), elitism);
  auto* scaling = twoWay(
      "ga.scaling",
      {{tr("shift"), tr("Shift (a remedy): the worst score becomes 0")},
       {tr("faithful (GAlib)"), tr("Faithful to GAlib: uniform selection if any F < 0")}},
      [&ga] { return ga.scaling == ScalingMode::Shift; },
      [&ga](bool first) { ga.scaling = first ? ScalingMode::Shift : ScalingMode::Faithful; });
  form->addRow(tr("Scaling"), scaling);
  m_gaEditors = {crossover, mutation, elitism, scaling};
  auto& cma = m_params.optimizer.cmaes;
  auto* lambda = integer("cmaes.population", [&cma]() -> int& { return cma.population; });
  lambda->setSpecialValueText(tr("default (4 + 3 ln n)"));
  form->addRow(tr("CMA-ES λ"), lambda);
  auto* sigma = dbl("cmaes.sigma0", 3, 0.05, [&cma]() -> double& { return cma.sigma0; });
  form->addRow(tr("CMA-ES σ₀"), sigma);
  m_cmaEditors = {lambda, sigma};
  auto& nsga = m_params.optimizer.nsga2;
  auto* nsgaPopulation = integer("nsga2.population", [&nsga]() -> int& { return nsga.population; });
  nsgaPopulation->setSingleStep(4);  // a multiple of 4
  form->addRow(tr("NSGA-II population"), nsgaPopulation);
  auto* nsgaGenerations = integer("nsga2.generations", [&nsga]() -> int& { return nsga.generations; });
  form->addRow(tr("NSGA-II generations"), nsgaGenerations);
  m_nsgaEditors = {nsgaPopulation, nsgaGenerations};

  // Gait.
  layout->addWidget(formGroup(tr("Gait"), &form));
  m_methodBox = new QComboBox;
  m_methodBox->setObjectName("gait.method");
  addChoice(m_methodBox, tr("Angles"), tr("Angles: a state machine of joint angles"));
  addChoice(m_methodBox, tr("Locus"), tr("Locus: endpoint positions, reached by inverse kinematics"));
  addChoice(m_methodBox, tr("Ellipse"), tr("Ellipse: the endpoint follows a half-ellipse"));
  connect(m_methodBox, &QComboBox::currentIndexChanged, this, [this](int i) {
    m_method = kMethods[std::max(0, i)];
    updatePatternChoices();
    changed();
  });
  m_editors.push_back(m_methodBox);
  form->addRow(tr("Method"), m_methodBox);
  m_patternBox = new QComboBox;
  m_patternBox->setObjectName("gait.pattern");
  addChoice(m_patternBox, tr("Trot"), tr("Trot: diagonal legs together"));
  addChoice(m_patternBox, tr("Walk"), tr("Walk: one leg at a time"));
  connect(m_patternBox, &QComboBox::currentIndexChanged, this, [this](int i) {
    m_pattern = kPatterns[std::max(0, i)];
    changed();
  });
  m_editors.push_back(m_patternBox);
  form->addRow(tr("Pattern"), m_patternBox);
  auto& gait = m_params.gait;
  form->addRow(tr("States per cycle"), integer("gait.states", [&gait]() -> int& { return gait.states; }));
  form->addRow(tr("Speed k min"),
               dbl("gait.velocity_min", 2, 0.05, [&gait]() -> double& { return gait.velocityMin; }));
  form->addRow(tr("Speed k max"),
               dbl("gait.velocity_max", 2, 0.05, [&gait]() -> double& { return gait.velocityMax; }));
  auto* rule = twoWay(
      "gait.speed_rule",
      {{tr("paper (eq. 1)"), tr("The paper's eq. 1: V = k × way, k in 1/s")},
       {tr("servo fraction"), tr("Servo fraction: k × the maximum speed for the longest way")}},
      [&gait] { return gait.speedRule == SpeedRule::Paper; },
      [&gait](bool first) { gait.speedRule = first ? SpeedRule::Paper : SpeedRule::ServoFraction; });
  form->addRow(tr("Speed rule"), rule);
  auto* bounds = twoWay(
      "gait.ellipse_layout",
      {{tr("paper"), tr("The paper's: the leg's whole reach")},
       {tr("assisted"), tr("Assisted: reachable paths only")}},
      [&gait] { return gait.ellipseLayout == EllipseLayout::Paper; },
      [&gait](bool first) { gait.ellipseLayout = first ? EllipseLayout::Paper : EllipseLayout::Assisted; });
  form->addRow(tr("Ellipse bounds"), bounds);

  // Simulation.
  layout->addWidget(formGroup(tr("Simulation"), &form));
  auto& walk = m_params.walk;
  auto& physics = m_params.physics;
  form->addRow(tr("Walk time"), dbl("walk.time", 1, 5.0, [&walk]() -> double& { return walk.time; }));
  form->addRow(tr("Time step"),
               dbl("physics.time_step", 4, 0.001, [&physics]() -> double& { return physics.timeStep; }));
  form->addRow(tr("Control period"), dbl("physics.control_period", 4, 0.005,
                                         [&physics]() -> double& { return physics.controlPeriod; }));
  form->addRow(tr("Friction"),
               twoWay(
                   "physics.friction_directions",
                   {{tr("along the slip"), tr("Along the slip: the same in every direction")},
                    {tr("fixed directions"), tr("ODE's fixed directions")}},
                   [&physics] { return physics.frictionDirections == FrictionDirections::Slip; },
                   [&physics](bool first) {
                     physics.frictionDirections =
                         first ? FrictionDirections::Slip : FrictionDirections::Fixed;
                   }));
  m_worldBox = new QComboBox;
  m_worldBox->setObjectName("world");
  addChoice(m_worldBox, tr("flat ground"), tr("The flat plane y = 0 (no world file)"));
  m_worldBox->setItemData(0, QString(), kWorldFileRole);
  for (const WorldPreset& w : worldPresets()) {
    if (w.name == "flat") continue;  // (the same walks as the flat ground)
    addChoice(m_worldBox, w.title, tr("%1 (resources/worlds/%2.json)").arg(w.title, w.name));
    m_worldBox->setItemData(m_worldBox->count() - 1, w.file, kWorldFileRole);
  }
  addChoice(m_worldBox, tr("Open world file…"), tr("A world file of your own (docs/world-file.md)"));
  m_worldBox->setItemData(m_worldBox->count() - 1, kOpenWorldItem, kWorldFileRole);
  connect(m_worldBox, &QComboBox::activated, this, &EvolutionPanel::worldChosen);
  m_editors.push_back(m_worldBox);
  form->addRow(tr("World"), m_worldBox);
  auto& verify = m_params.verify;
  auto* check = dbl("verify.time_step", 4, 0.0005, [&verify]() -> double& { return verify.timeStep; });
  check->setSpecialValueText(tr("off"));
  form->addRow(tr("Reference check"), check);

  // Run.
  layout->addWidget(formGroup(tr("Run"), &form));
  m_seed = new QSpinBox;
  m_seed->setObjectName("seed");
  m_seed->setRange(0, 2147483647);
  m_seed->setValue(1);
  m_seed->setToolTip(tr("The same seed and settings give the same run"));
  m_editors.push_back(m_seed);
  form->addRow(tr("Seed"), m_seed);
  m_workers = new QSpinBox;
  m_workers->setObjectName("workers");
  m_workers->setRange(1, 1024);
  m_workers->setValue(std::max(1, QThread::idealThreadCount()));
  m_workers->setToolTip(tr("Walk worker processes (results do not depend on it)"));
  m_editors.push_back(m_workers);
  form->addRow(tr("Workers"), m_workers);
  connect(m_workers, &QSpinBox::valueChanged, this, [this] {
    if (!m_locked) showStatus();
  });
  layout->addStretch(1);
  placeInScrollArea(this, content, 12);
  refresh();
  changed();
}

std::uint64_t EvolutionPanel::seed() const { return static_cast<std::uint64_t>(m_seed->value()); }
int EvolutionPanel::workers() const { return m_workers->value(); }
void EvolutionPanel::setWorkers(int workers) { m_workers->setValue(workers); }

QStringList EvolutionPanel::problems() const {
  QStringList out;
  try {
    checkParams(m_params, "parameters");
  } catch (const InputError& e) {
    for (const std::string& p : e.problems()) out << QString::fromStdString(p);
  }
  std::string why;
  if (!gaitCombinationAllowed(m_method, m_pattern, &why))
    out << tr("gait: %1 with %2: %3")
               .arg(QString::fromStdString(toString(m_method)), QString::fromStdString(toString(m_pattern)),
                    QString::fromStdString(why));
  return out;
}

void EvolutionPanel::setSettings(const Params& params, GaitMethod method, GaitPattern pattern,
                                 std::uint64_t seed) {
  m_params = params;
  m_method = method;
  m_pattern = pattern;
  m_seed->setValue(static_cast<int>(std::min<std::uint64_t>(seed, 2147483647)));
  refresh();
  changed();
}

void EvolutionPanel::setRunActions(const QList<QAction*>& actions) {
  for (QAction* a : actions) {
    auto* b = new QToolButton;
    b->setDefaultAction(a);
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    m_buttons->layout()->addWidget(b);
  }
}

void EvolutionPanel::setLocked(bool locked) {
  if (locked == m_locked) return;
  m_locked = locked;
  for (QWidget* w : m_editors) w->setEnabled(!locked);
  if (locked)
    m_problems->setText(tr("Running: the settings are locked until the run ends."));
  else
    changed();
}

void EvolutionPanel::refresh() {
  {
    std::vector<std::unique_ptr<QSignalBlocker>> blockers;
    for (QWidget* w : m_editors) blockers.push_back(std::make_unique<QSignalBlocker>(w));
    for (const auto& put : m_refreshers) put();
    for (int i = 0; i < 3; ++i)
      if (kMethods[i] == m_method) m_methodBox->setCurrentIndex(i);
    for (int i = 0; i < 2; ++i)
      if (kPatterns[i] == m_pattern) m_patternBox->setCurrentIndex(i);
    showWorldChoice();
  }
  updatePatternChoices();
}

void EvolutionPanel::updatePatternChoices() {
  // Patterns the method cannot take are disabled, with the reason as their tooltip.
  auto* model = qobject_cast<QStandardItemModel*>(m_patternBox->model());
  int firstAllowed = -1;
  for (int i = 0; i < 2; ++i) {
    std::string why;
    const bool ok = gaitCombinationAllowed(m_method, kPatterns[i], &why);
    QStandardItem* item = model->item(i);
    item->setEnabled(ok);
    item->setToolTip(ok ? item->data(kChoiceDescriptionRole).toString() : QString::fromStdString(why));
    if (ok && firstAllowed < 0) firstAllowed = i;
  }
  if (!gaitCombinationAllowed(m_method, m_pattern) && firstAllowed >= 0)
    m_patternBox->setCurrentIndex(firstAllowed);  // (sets m_pattern through its signal)
  // Settings that belong to the other optimizer are greyed out.
  const OptimizerKind k = m_params.optimizer.kind;
  for (QWidget* w : m_gaEditors) w->setEnabled(k == OptimizerKind::Ga && m_seed->isEnabled());
  for (QWidget* w : m_cmaEditors) w->setEnabled(k == OptimizerKind::CmaEs && m_seed->isEnabled());
  for (QWidget* w : m_nsgaEditors) w->setEnabled(k == OptimizerKind::Nsga2 && m_seed->isEnabled());
}

void EvolutionPanel::changed() {
  updatePatternChoices();
  showStatus();
  emit settingsChanged();
}

void EvolutionPanel::setWalkCost(double cpuSecondsPerSimulatedSecond) {
  m_walkCost = cpuSecondsPerSimulatedSecond;
  if (!m_locked) showStatus();
}

QString EvolutionPanel::status() const { return m_problems->text(); }

void EvolutionPanel::showStatus() {
  const QStringList p = problems();
  if (!p.isEmpty()) {
    m_problems->setText("<span style='color:#b00020'>✖ " + p.join("<br>").toHtmlEscaped() + "</span>");
    return;
  }
  QString cost = tr("at most %L1 walks").arg(evaluationBudget(m_params.optimizer));
  if (m_walkCost >= 0) {
    const double seconds =
        estimatedSeconds(evaluationBudget(m_params.optimizer), m_walkCost * m_params.walk.time, workers(),
                         QThread::idealThreadCount());
    cost += tr(", about %1 on %2")
                .arg(RunStatusBar::formatEstimate(seconds),
                     workers() == 1 ? tr("1 worker") : tr("%1 workers").arg(workers()));
  }
  m_problems->setText(tr("<span style='color:#2e7d32'>✔ Ready: %1. Press Start (F5).</span>").arg(cost));
}

bool EvolutionPanel::loadParameters(const QString& path, QString* error) {
  try {
    Params loaded = loadParams(path.toStdString());
    checkParams(loaded, path.toStdString());
    m_params = loaded;
  } catch (const InputError& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  refresh();
  changed();
  return true;
}

bool EvolutionPanel::saveParameters(const QString& path, QString* error) const {
  try {
    saveParams(m_params, path.toStdString());
    return true;
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
}

void EvolutionPanel::chooseAndLoadParameters(const QString& folder) {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Load parameters"), folder, tr("Parameter files (*.json)"));
  if (path.isEmpty()) return;
  if (QString error; !loadParameters(path, &error))
    QMessageBox::warning(this, tr("Load parameters"), tr("The parameters were not loaded:\n%1").arg(error));
}

void EvolutionPanel::chooseAndSaveParameters(const QString& folder) {
  QString path = QFileDialog::getSaveFileName(this, tr("Save parameters"), folder + "/params.json",
                                              tr("Parameter files (*.json)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += ".json";
  if (QString error; !saveParameters(path, &error))
    QMessageBox::warning(this, tr("Save parameters"), tr("The parameters were not saved:\n%1").arg(error));
}

QString EvolutionPanel::worldArguments() const {
  const QString argument = worldArgument(m_worldFile);
  return argument.isEmpty() ? QString() : "--world " + argument;
}

bool EvolutionPanel::setWorldFile(const QString& path, QString* error) {
  WorldSpec world;
  QString file;
  if (!path.isEmpty()) {
    try {
      world = readWorldSpec(path.toStdString());
    } catch (const InputError& e) {
      *error = QString::fromStdString(e.what());
      return false;
    }
    file = QFileInfo(path).absoluteFilePath();
  }
  m_world = std::move(world);
  m_worldFile = file;
  showWorldChoice();
  changed();
  emit worldChanged();
  return true;
}

void EvolutionPanel::showWorldChoice() {
  int index = m_worldBox->findData(m_worldFile, kWorldFileRole);
  if (index < 0) {  // a file of its own: listed before "Open world file…"
    index = m_worldBox->count() - 1;
    m_worldBox->insertItem(index, QFileInfo(m_worldFile).fileName());
    const QString tip = tr("%1 (%2)").arg(QString::fromStdString(m_world.name), m_worldFile);
    m_worldBox->setItemData(index, tip, Qt::ToolTipRole);
    m_worldBox->setItemData(index, tip, kChoiceDescriptionRole);
    m_worldBox->setItemData(index, m_worldFile, kWorldFileRole);
  }
  const QSignalBlocker blocker(m_worldBox);
  m_worldBox->setCurrentIndex(index);
  const QString argument = worldArguments();
  m_worldBox->setToolTip(tr("The ground every walk of the run is on (docs/world-file.md); on the command "
                            "line: leggen-cli evolve %1")
                             .arg(argument.isEmpty() ? tr("without --world") : argument));
}

void EvolutionPanel::worldChosen(int index) {
  const QString file = m_worldBox->itemData(index, kWorldFileRole).toString();
  if (file == kOpenWorldItem) {
    const QString chosen = m_chooseWorldFile
                               ? m_chooseWorldFile()
                               : QFileDialog::getOpenFileName(this, tr("Open world file"), worldsDirectory(),
                                                              tr("World files (*.json)"));
    if (chosen.isEmpty() || !openWorld(chosen)) showWorldChoice();  // back to the world walked on
    return;
  }
  if (file != m_worldFile && !openWorld(file)) showWorldChoice();
}

bool EvolutionPanel::openWorld(const QString& path) {
  QString error;
  if (setWorldFile(path, &error)) return true;
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Open world file"),
                              tr("The world was not loaded:\n%1\n\nRuns walk on %2 as before.")
                                  .arg(error, QString::fromStdString(m_world.name)),
                              QMessageBox::Ok, this);
  box->setObjectName("worldErrorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal, does not block the event loop
  return false;
}

void EvolutionPanel::saveSettings(QSettings& settings) const {
  settings.setValue("evolution/params", QString::fromStdString(paramsToJsonText(m_params)));
  settings.setValue("evolution/method", QString::fromStdString(toString(m_method)));
  settings.setValue("evolution/pattern", QString::fromStdString(toString(m_pattern)));
  settings.setValue("evolution/seed", m_seed->value());
  settings.setValue("evolution/workers", m_workers->value());
  settings.setValue("evolution/world", m_worldFile);
}

QString EvolutionPanel::restoreSettings(QSettings& settings, QString* worldProblem) {
  if (!settings.contains("evolution/params")) return {};
  try {
    const Params params = parseParams(settings.value("evolution/params").toString().toStdString(),
                                      "the last session's parameters");
    checkParams(params, "the last session's parameters");
    const GaitMethod method = parseGaitMethod(settings.value("evolution/method").toString().toStdString(),
                                              "the last session's method");
    const GaitPattern pattern = parseGaitPattern(settings.value("evolution/pattern").toString().toStdString(),
                                                 "the last session's pattern");
    bool seedOk = false, workersOk = false;
    const qlonglong seed = settings.value("evolution/seed").toLongLong(&seedOk);
    const int workers = settings.value("evolution/workers").toInt(&workersOk);
    if (!seedOk || seed < 0 || !workersOk || workers < 1)
      throw InputError("the last session's seed or workers are not numbers of their range");
    setSettings(params, method, pattern, static_cast<std::uint64_t>(seed));
    setWorkers(workers);
    // A world file that no longer reads leaves the flat ground (the rest is restored), and says why.
    if (QString error; !setWorldFile(settings.value("evolution/world").toString(), &error) && worldProblem)
      *worldProblem = error;
    return {};
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
}

}  // namespace leggen::ui
