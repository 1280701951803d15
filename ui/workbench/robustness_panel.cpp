#include "workbench/robustness_panel.h"

#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "charts/chart_export.h"
#include "charts/robustness_chart.h"
#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"
#include "leggen/sim/world_spec.h"
#include "viewport/elided_label.h"
#include "workbench/robustness_worker.h"
#include "workbench/world_presets.h"

namespace leggen::ui {
namespace {

namespace fs = std::filesystem;

constexpr int kOpenWorldFile = -1;  // the item data of "Open world file…"

// A path as messages show it: from the folder that holds resources/ (the repository, or the
// installed data) when it is in there, else as it is.
QString shownPath(const QString& path) {
  const QString worlds = worldsDirectory();
  if (worlds.isEmpty()) return path;
  const QString root = QDir::cleanPath(worlds + "/../..");
  const QString relative = QDir(root).relativeFilePath(QFileInfo(path).absoluteFilePath());
  return relative.startsWith("..") ? path : relative;
}

// A subject's name short enough for the panel (the whole path is its tooltip): the run folder's
// name, "RUN/champion.json" for a champion file, "RUN gen G #I" for a walk of a run.
QString shortSubjectName(const QString& name) {
  const QRegularExpressionMatch walk =
      QRegularExpression("^(.*) generation (\\d+) individual (\\d+)$").match(name);
  if (walk.hasMatch())
    return QString("%1 gen %2 #%3")
        .arg(QFileInfo(walk.captured(1)).fileName(), walk.captured(2), walk.captured(3));
  const QFileInfo file(name);
  if (file.fileName() == "champion.json") return QFileInfo(file.path()).fileName() + "/champion.json";
  return file.fileName().isEmpty() ? name : file.fileName();
}

// "Cannot use the world file …", naming the file once (the loader's messages begin with it).
QString worldFileProblem(const QString& shown, const QString& why) {
  return why.startsWith(shown) ? QObject::tr("Cannot use the world file %1").arg(why)
                               : QObject::tr("Cannot use the world file %1: %2").arg(shown, why);
}

// The chart shown before any measurement, saying where the figures come.
QChart* emptyFigure() {
  auto* chart = new QChart;
  chart->setTitle(QObject::tr("The figures of a measurement appear here"));
  chart->legend()->hide();
  return chart;
}

QString number(double v) { return QString::number(v, 'f', 3); }

// The kinds of the figures of F against a drawn size: those walked, but the terrain's seed (it
// has no size to speak of), as the command draws them.
std::vector<PerturbationKind> sizedKinds(const std::vector<RobustnessWalk>& walks) {
  std::vector<PerturbationKind> kinds;
  for (int k = 0; k < kPerturbationKinds; ++k) {
    const auto kind = static_cast<PerturbationKind>(k);
    if (kind == PerturbationKind::Terrain) continue;
    if (std::any_of(walks.begin(), walks.end(),
                    [&](const RobustnessWalk& w) { return w.group == toString(kind); }))
      kinds.push_back(kind);
  }
  return kinds;
}

QChart* boxFigure(const std::vector<RobustnessSubject>& subjects, const std::vector<RobustnessWalk>& walks,
                  const std::string& label) {
  return createRobustnessBoxChart(subjects, walks, label,
                                  QString::fromStdString("F on drawn worlds: " + label));
}

QChart* sizeFigure(const std::vector<RobustnessSubject>& subjects, const std::vector<RobustnessWalk>& walks,
                   PerturbationKind kind) {
  return createPerturbationSizeChart(subjects, walks, kind,
                                     QString::fromStdString("F against the " + sizeLabel(kind)));
}

}  // namespace

RobustnessPanel::RobustnessPanel(QWidget* parent)
    : QWidget(parent), m_controller(new RobustnessController(this)), m_workers([] { return 1; }) {
  m_chooseWorldFile = [this] {
    return QFileDialog::getOpenFileName(this, tr("Open world file"), worldsDirectory(),
                                        tr("World files (*.json)"));
  };
  m_chooseFolder = [this] {
    QSettings settings;
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Save the measurement into a folder"),
                                          settings.value("paths/robustness", QDir::homePath()).toString());
    if (!dir.isEmpty()) settings.setValue("paths/robustness", dir);
    return dir;
  };

  m_subjectLabel = new ElidedLabel;
  m_subjectLabel->setObjectName("subject");
  m_take = new QPushButton(tr("Use shown"));
  m_take->setObjectName("takeSubject");
  m_take->setToolTip(
      tr("Measure the walk shown: the one picked in the scatter, the gait opened, or else the champion of "
         "the run "
         "in the charts"));
  auto* subjectRow = new QHBoxLayout;
  subjectRow->addWidget(m_subjectLabel, 1);
  subjectRow->addWidget(m_take);

  m_world = new QComboBox;
  m_world->setObjectName("robustnessWorld");
  m_world->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  m_world->setMinimumContentsLength(12);
  m_trials = new QSpinBox;
  m_trials->setObjectName("trials");
  m_trials->setRange(1, 100000);
  m_trials->setValue(10);
  m_trials->setToolTip(tr("Drawn worlds per kind, and varying everything (leggen-cli robustness --trials)"));
  m_run = new QPushButton(QIcon::fromTheme("media-playback-start"), tr("Run"));
  m_run->setObjectName("run");
  m_stop = new QPushButton(QIcon::fromTheme("media-playback-stop"), tr("Stop"));
  m_stop->setObjectName("stop");
  auto* trialsRow = new QHBoxLayout;
  trialsRow->addWidget(m_trials, 1);
  trialsRow->addWidget(m_run);
  trialsRow->addWidget(m_stop);

  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->addRow(tr("Champion"), subjectRow);
  form->addRow(tr("World"), m_world);
  form->addRow(tr("Trials"), trialsRow);

  m_progress = new QProgressBar;
  m_progress->setObjectName("progress");
  m_progress->setRange(0, 1);
  m_progress->setValue(0);
  m_progress->setFormat(tr("%v / %m walks"));
  m_progress->setTextVisible(false);  // (until a measurement starts)
  m_message = new QLabel;
  m_message->setObjectName("message");
  m_message->setWordWrap(true);
  m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);

  m_table = new QTableWidget(0, 8);
  m_table->setObjectName("summary");
  // (two lines: each column as narrow as its numbers)
  m_table->setHorizontalHeaderLabels({tr("group"), tr("walks"), tr("fell"), tr("F\nmed"), tr("F\nq1–q3"),
                                      tr("F\nworst"), tr("D\nmed"), tr("G\nmed")});
  const QStringList tips{tr("The drawn worlds: nominal, one kind varied alone, or all kinds at once"),
                         tr("Walks on these worlds"),
                         tr("Walks that fell, of all"),
                         tr("Fitness F, median"),
                         tr("Fitness F, first and third quartiles"),
                         tr("Fitness F, the lowest"),
                         tr("Distance D (m), median"),
                         tr("Instability G (rad/s), median")};
  for (int c = 0; c < tips.size(); ++c) m_table->horizontalHeaderItem(c)->setToolTip(tips[c]);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->verticalHeader()->hide();
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // Compact, so that the eight columns fit the 400 px column of a 1280 × 800 window.
  QFont small = m_table->font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  m_table->setFont(small);
  m_table->horizontalHeader()->setFont(small);
  m_table->setStyleSheet("QTableView::item { padding: 0px 1px; } QHeaderView::section { padding: 1px 2px; }");
  m_table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  m_table->verticalHeader()->setDefaultSectionSize(QFontMetrics(small).height() + 4);
  m_table->setWordWrap(false);

  m_figure = new QComboBox;
  m_figure->setObjectName("figure");
  m_figure->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  m_figure->setMinimumContentsLength(12);
  m_save = new QPushButton(tr("Save…"));
  m_save->setObjectName("save");
  m_save->setToolTip(
      tr("Write walks.csv, summary.csv, world.json and the figures (PNG and SVG) into a folder, "
         "as leggen-cli robustness --out does"));
  auto* figureRow = new QHBoxLayout;
  figureRow->addWidget(m_figure, 1);
  figureRow->addWidget(m_save);

  m_chartView = new QChartView(emptyFigure());
  m_chartView->setObjectName("chartView");
  m_chartView->setRenderHint(QPainter::Antialiasing);
  m_chartView->setMinimumHeight(160);

  // The table as tall as its rows (at most), the figure the rest.
  m_table->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(form);
  layout->addWidget(m_progress);
  layout->addWidget(m_message);
  layout->addWidget(m_table);
  layout->addLayout(figureRow);
  layout->addWidget(m_chartView, 1);

  fillWorlds();
  m_subjectLabel->setText(tr("(none)"));
  showMessage(
      tr("Pick a champion: press \"Use shown\" with a run in the charts, a walk picked in the scatter "
         "or a gait opened (or Run → Robustness…)."),
      false);
  clearResults();

  connect(m_take, &QPushButton::clicked, this, &RobustnessPanel::subjectRequested);
  connect(m_world, &QComboBox::activated, this, &RobustnessPanel::worldActivated);
  connect(m_run, &QPushButton::clicked, this, [this] { run(); });
  connect(m_stop, &QPushButton::clicked, this, &RobustnessPanel::stop);
  connect(m_save, &QPushButton::clicked, this, [this] {
    const QString dir = m_chooseFolder();
    if (!dir.isEmpty()) save(dir);
  });
  connect(m_figure, &QComboBox::currentIndexChanged, this, &RobustnessPanel::showFigure);
  connect(m_controller, &RobustnessController::busyChanged, this, [this](bool busy) {
    updateControls();
    emit busyChanged(busy);
  });
  connect(m_controller, &RobustnessController::progressed, this, [this](qint64 done, qint64 total) {
    m_progress->setRange(0, static_cast<int>(total));
    m_progress->setValue(static_cast<int>(done));
  });
  connect(m_controller, &RobustnessController::finished, this,
          [this](const std::vector<RobustnessWalk>& walks) {
            m_walks = walks;
            m_summaries = summarizeRobustness(m_measured, m_walks);
            showResults();
            showMessage(
                tr("%1 walks of %2 on \"%3\": the summary below; Save… writes it with the walks and figures.")
                    .arg(m_walks.size())
                    .arg(shortSubjectName(QString::fromStdString(m_measured.front().name)),
                         QString::fromStdString(m_measuredWorld.name)),
                false);
          });
  connect(m_controller, &RobustnessController::stopped, this, [this] {
    showMessage(tr("Stopped after %1 of %2 walks: nothing measured (the walk processes have ended).")
                    .arg(m_progress->value())
                    .arg(m_progress->maximum()),
                false);
  });
  connect(m_controller, &RobustnessController::failed, this, [this](const QString& message) {
    showMessage(tr("The measurement failed: %1").arg(message), true);
  });
  updateControls();
}

void RobustnessPanel::fillWorlds() {
  m_world->clear();
  for (const WorldPreset& p : worldPresets()) {
    try {
      if (!variesAnything(readWorldSpec(p.file.toStdString()).perturbations)) continue;
    } catch (const std::exception&) {
      continue;  // (worldPresets lists only files that read)
    }
    m_world->addItem(p.title, p.file);
    m_world->setItemData(m_world->count() - 1, QString("%1 (--world %2)").arg(shownPath(p.file), p.name),
                         Qt::ToolTipRole);
  }
  m_world->addItem(tr("Open world file…"), kOpenWorldFile);
  m_world->setCurrentIndex(0);
  m_lastWorld = m_world->count() > 1 ? 0 : -1;
  if (m_lastWorld < 0) m_world->setCurrentIndex(-1);
}

QString RobustnessPanel::worldFile() const {
  const QVariant data = m_world->currentData();
  return data.typeId() == QMetaType::QString ? data.toString() : QString();
}

void RobustnessPanel::worldActivated(int index) {
  if (m_world->itemData(index).typeId() == QMetaType::QString) {
    m_lastWorld = index;
    return;
  }
  m_world->setCurrentIndex(m_lastWorld);  // until a file is chosen and reads
  const QString file = m_chooseWorldFile();
  if (!file.isEmpty()) chooseWorldFile(file);
}

bool RobustnessPanel::chooseWorldFile(const QString& file) {
  const QString shown = shownPath(file);
  try {
    const WorldSpec world = readWorldSpec(file.toStdString());
    if (!variesAnything(world.perturbations)) {
      showMessage(
          tr("%1: the world \"%2\" has no perturbation set (or it varies nothing): nothing to measure. "
             "A world to measure on has a \"perturbations\" section (docs/world-file.md).")
              .arg(shown, QString::fromStdString(world.name)),
          true);
      return false;
    }
    const QString canonical = QFileInfo(file).canonicalFilePath();
    int at = m_world->findData(canonical);
    if (at < 0) {
      at = m_world->count() - 1;  // before "Open world file…"
      m_world->insertItem(at, QString::fromStdString(world.name), canonical);
      m_world->setItemData(at, shown, Qt::ToolTipRole);
    }
    m_world->setCurrentIndex(at);
    m_lastWorld = at;
    showMessage(tr("World: %1").arg(shown), false);
    return true;
  } catch (const std::exception& e) {
    // (the loader's message names the file as it was given, and the field)
    QString why = QString::fromUtf8(e.what());
    why.replace(file, shown);
    showMessage(worldFileProblem(shown, why), true);
    return false;
  }
}

bool RobustnessPanel::setSubject(RobustnessSubject subject) {
  if (busy()) return false;
  m_subjectLabel->setText(tr("%1 · %2").arg(shortSubjectName(QString::fromStdString(subject.name)),
                                            QString::fromStdString(subject.label)));
  m_subjectLabel->setToolTip(QString::fromStdString(subject.name));
  m_subject = std::move(subject);
  showMessage(tr("Press Run to walk it on the chosen world's drawn worlds."), false);
  updateControls();
  return true;
}

void RobustnessPanel::setSubjectProblem(const QString& problem) {
  if (busy()) return;
  m_subject.reset();
  m_subjectLabel->setText(tr("(none)"));
  showMessage(problem, true);
  updateControls();
}

bool RobustnessPanel::busy() const { return m_controller->busy(); }

bool RobustnessPanel::run() {
  if (busy()) return false;
  if (!m_subject) {
    showMessage(
        tr("No champion to measure: press \"Use shown\" with a run in the charts, a walk picked in the "
           "scatter or a gait opened."),
        true);
    return false;
  }
  const QString file = worldFile();
  if (file.isEmpty()) {
    showMessage(tr("No world to measure on: choose one with a perturbation set (Open world file…)."), true);
    return false;
  }
  RobustnessJob job;
  try {
    job.request.world = readWorldSpec(file.toStdString());  // (read again: the file may have changed)
  } catch (const std::exception& e) {
    QString why = QString::fromUtf8(e.what());
    showMessage(worldFileProblem(shownPath(file), why.replace(file, shownPath(file))), true);
    return false;
  }
  if (!variesAnything(job.request.world.perturbations)) {
    showMessage(tr("%1: the world \"%2\" has no perturbation set (or it varies nothing): nothing to measure.")
                    .arg(shownPath(file), QString::fromStdString(job.request.world.name)),
                true);
    return false;
  }
  job.request.trials = m_trials->value();
  job.subjects = {*m_subject};
  job.workers = std::max(1, m_workers());
  clearResults();
  m_measured = job.subjects;
  m_measuredWorld = job.request.world;
  const std::size_t groups = robustnessGroups(job.request.world).size();
  const std::size_t total = 1 + (groups - 1) * static_cast<std::size_t>(job.request.trials);
  m_progress->setRange(0, static_cast<int>(total));
  m_progress->setValue(0);
  m_progress->setTextVisible(true);
  showMessage(tr("Walking %1 walks (%2 groups) on %3 worker(s)…").arg(total).arg(groups).arg(job.workers),
              false);
  return m_controller->start(std::move(job));
}

void RobustnessPanel::stop() {
  if (!busy()) return;
  showMessage(tr("Stopping…"), false);
  m_controller->stop();
}

void RobustnessPanel::clearResults() {
  m_walks.clear();
  m_summaries.clear();
  m_table->setRowCount(0);
  m_table->setMaximumHeight(m_table->horizontalHeader()->sizeHint().height() + 2 * m_table->frameWidth() +
                            3 * m_table->verticalHeader()->defaultSectionSize());  // (room for the figure)
  m_figure->clear();
  QChart* old = m_chartView->chart();
  m_chartView->setChart(emptyFigure());
  delete old;
  updateControls();
}

void RobustnessPanel::showResults() {
  m_table->setRowCount(static_cast<int>(m_summaries.size()));
  for (int r = 0; r < static_cast<int>(m_summaries.size()); ++r) {
    const RobustnessSummary& s = m_summaries[static_cast<std::size_t>(r)];
    const QStringList cells{shortGroupName(s.group),
                            QString::number(s.walks),
                            QString("%1 %").arg(std::lround(s.fallRate * 100)),
                            number(s.fitness.median),
                            number(s.fitness.q1) + "–" + number(s.fitness.q3),
                            number(s.fitness.worst),
                            number(s.distance.median),
                            number(s.instability.median)};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      m_table->setItem(r, c, item);
    }
    m_table->item(r, 0)->setData(Qt::UserRole, QString::fromStdString(s.group));
    m_table->item(r, 0)->setToolTip(QString::fromStdString(s.group));
    if (s.blewUp > 0)
      m_table->item(r, 2)->setToolTip(tr("%1 walk(s) blew up (physics failure)").arg(s.blewUp));
  }
  // The whole table in view, the figure below taking the rest.
  m_table->resizeColumnsToContents();
  int width = m_table->verticalHeader()->width() + 2 * m_table->frameWidth();
  for (int c = 0; c < m_table->columnCount(); ++c) width += m_table->columnWidth(c);
  const bool scrolls = width > m_table->viewport()->width() + m_table->verticalHeader()->width();
  const int tableHeight = m_table->horizontalHeader()->sizeHint().height() + 2 * m_table->frameWidth() +
                          m_table->rowCount() * m_table->verticalHeader()->defaultSectionSize() +
                          (scrolls ? m_table->horizontalScrollBar()->sizeHint().height() : 0);
  m_table->setMaximumHeight(tableHeight);
  m_figure->blockSignals(true);
  m_figure->clear();
  for (const std::string& label : robustnessLabels(m_measured))
    m_figure->addItem(tr("F per group of worlds: %1").arg(QString::fromStdString(label)),
                      QString::fromStdString(label));
  for (const PerturbationKind kind : sizedKinds(m_walks))
    m_figure->addItem(tr("F against the %1").arg(QString::fromStdString(sizeLabel(kind))),
                      static_cast<int>(kind));
  m_figure->blockSignals(false);
  m_figure->setCurrentIndex(0);
  showFigure();
  updateControls();
}

void RobustnessPanel::showFigure() {
  const QVariant data = m_figure->currentData();
  QChart* chart = nullptr;
  if (m_walks.empty() || !data.isValid())
    chart = emptyFigure();
  else if (data.typeId() == QMetaType::QString)
    chart = boxFigure(m_measured, m_walks, data.toString().toStdString());
  else
    chart = sizeFigure(m_measured, m_walks, static_cast<PerturbationKind>(data.toInt()));
  // A dozen groups under a 400 px plot: their names stand upright, in a smaller font, and the
  // axis' title goes (the names say it; the saved figure, wider, keeps it).
  for (QAbstractAxis* axis : chart->axes(Qt::Horizontal))
    if (auto* categories = qobject_cast<QBarCategoryAxis*>(axis)) {
      categories->setLabelsAngle(-90);
      QFont font = categories->labelsFont();
      font.setPointSizeF(font.pointSizeF() * 0.85);
      categories->setLabelsFont(font);
      categories->setTitleVisible(false);
    }
  QChart* old = m_chartView->chart();
  m_chartView->setChart(chart);
  delete old;
}

bool RobustnessPanel::save(const QString& dir) {
  if (m_walks.empty()) {
    showMessage(tr("Nothing to save yet: run a measurement first."), true);
    return false;
  }
  try {
    const fs::path out = dir.toStdString();
    fs::create_directories(out);
    writeFileAtomically((out / "walks.csv").string(), robustnessWalksCsv(m_measured, m_walks));
    writeFileAtomically((out / "summary.csv").string(), robustnessSummaryCsv(m_summaries));
    saveWorld(m_measuredWorld, (out / "world.json").string());
    const fs::path figures = out / "figures";
    fs::create_directories(figures);
    int written = 0;
    const auto write = [&](QChart* chart, const std::string& name) {
      const QString base = QString::fromStdString((figures / name).string());
      exportChart(chart, defaultFigureSize(), base + ".png", base + ".svg");
      ++written;
    };
    for (const std::string& label : robustnessLabels(m_measured))
      write(boxFigure(m_measured, m_walks, label), "fitness_by_perturbation_" + figureNamePart(label));
    for (const PerturbationKind kind : sizedKinds(m_walks))
      write(sizeFigure(m_measured, m_walks, kind), "fitness_against_" + toString(kind));
    showMessage(
        tr("Saved into %1: walks.csv, summary.csv, world.json and %2 figures (PNG and SVG) in figures/")
            .arg(shownPath(dir))
            .arg(written),
        false);
    return true;
  } catch (const std::exception& e) {
    showMessage(tr("Cannot save into %1: %2").arg(shownPath(dir), QString::fromUtf8(e.what())), true);
    return false;
  }
}

QString RobustnessPanel::message() const { return m_message->text(); }

void RobustnessPanel::showMessage(const QString& text, bool error) {
  m_messageIsError = error;
  m_message->setText(text);
  m_message->setStyleSheet(error ? "color: #b00020;" : QString());
}

void RobustnessPanel::updateControls() {
  const bool going = busy();
  m_take->setEnabled(!going);
  m_world->setEnabled(!going);
  m_trials->setEnabled(!going);
  m_run->setEnabled(!going);
  m_stop->setEnabled(going);
  m_save->setEnabled(!going && !m_walks.empty());
  m_figure->setEnabled(!m_walks.empty());
}

}  // namespace leggen::ui
