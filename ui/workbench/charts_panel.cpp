#include "workbench/charts_panel.h"

#include <QDir>
#include <QFileInfo>
#include <QMouseEvent>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTimer>
#include <QToolTip>
#include <QVBoxLayout>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <QtCharts/QXYSeries>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "charts/box_plot_chart.h"
#include "charts/chart_style.h"
#include "charts/design_chart.h"
#include "charts/fitness_chart.h"
#include "charts/front_chart.h"
#include "charts/hypervolume_chart.h"
#include "charts/scatter_chart.h"
#include "leggen/common/error.h"
#include "leggen/robot/robot_design.h"
#include "leggen/run/batch_report.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/run_folder.h"
#include "workbench/figure_view.h"
#include "workbench/legend_strip.h"
#include "workbench/published_batch.h"

namespace leggen::ui {
namespace {

void attach(QChart* chart, QAbstractSeries* s, QValueAxis* x, QValueAxis* y) {
  chart->addSeries(s);
  s->attachAxis(x);
  s->attachAxis(y);
}

QString walkText(const WalkRecord& w) {
  return QStringLiteral("generation %1, individual %2\nF %3\nD %4 m\nG %5 rad/s\nB %6")
      .arg(w.generation)
      .arg(w.index)
      .arg(w.fitness, 0, 'f', 4)
      .arg(w.distance, 0, 'f', 4)
      .arg(w.instability, 0, 'f', 4)
      .arg(w.contacts, 0, 'f', 3);
}

// The legend's labels of runs compared: what tells their names apart. Names sharing a long
// beginning ("…-seed1", "…-seed2" of two long folder names) lose it, cut after a separator, so
// that both fit side by side in the narrow panel (the series keep the whole names).
QStringList distinguishingLabels(const QStringList& names) {
  qsizetype common = names.isEmpty() ? 0 : names[0].size();
  for (const QString& n : names) {
    qsizetype i = 0;
    while (i < common && i < n.size() && n[i] == names[0][i]) ++i;
    common = i;
  }
  qsizetype cut = 0;  // just after the last separator of the common beginning
  for (qsizetype i = 0; i < common; ++i)
    if (QStringLiteral("-_ /.").contains(names[0][i])) cut = i + 1;
  constexpr qsizetype kWorthCutting = 6;
  if (cut < kWorthCutting) return names;
  QStringList out;
  for (const QString& n : names) out << QStringLiteral("…") + n.mid(cut);
  return out;
}

// The upper tabs: fitness | front hypervolume | design (a co-design run's).
constexpr int kFitnessTab = 0, kHypervolumeTab = 1, kDesignTab = 2;

// A batch or a comparison is not one run: its fitness chart alone, no tab of a run's front or design.
void hideHypervolumeTab(QTabWidget* tabs) {
  tabs->setCurrentIndex(kFitnessTab);
  tabs->setTabVisible(kHypervolumeTab, false);
  tabs->setTabVisible(kDesignTab, false);
}

// `fresh` in `view` in place of `shown`, which is deleted (a view deletes no chart it is given).
void replaceChart(QChartView* view, QChart*& shown, QChart* fresh) {
  QChart* old = std::exchange(shown, fresh);
  view->setChart(fresh);
  delete old;
}

void labelMarkers(QChart* chart, const QStringList& names, const QStringList& labels) {
  for (QLegendMarker* m : chart->legend()->markers())
    if (const qsizetype i = names.indexOf(m->series()->name()); i >= 0) m->setLabel(labels[i]);
}

}  // namespace

struct ChartsPanel::Comparison {
  std::vector<std::vector<GenerationStats>> logs;
  std::vector<QString> names;
  std::vector<WalkPoint> walks;  // group: the run's index
  QString fitnessTitle, scatterTitle;
};

ChartsPanel::ChartsPanel(QWidget* parent) : QWidget(parent) {
  m_plotTimer = new QTimer(this);
  m_plotTimer->setSingleShot(true);
  m_plotTimer->setInterval(kWalkPlotIntervalMs);
  connect(m_plotTimer, &QTimer::timeout, this, &ChartsPanel::plotProvisionalWalks);
  // Fitness per generation: the same series and colours as createFitnessChart.
  m_fitness = new QChart;
  m_genAxis = new QValueAxis;
  m_genAxis->setTitleText("generation");
  m_genAxis->setLabelFormat("%d");
  m_fAxis = new QValueAxis;
  m_fAxis->setTitleText("fitness F");
  m_fitness->addAxis(m_genAxis, Qt::AlignBottom);
  m_fitness->addAxis(m_fAxis, Qt::AlignLeft);
  m_lower = new QLineSeries;
  m_upper = new QLineSeries;
  attach(m_fitness, createBandSeries(m_lower, m_upper, "min–max", seriesColor(0)), m_genAxis, m_fAxis);
  m_mean = createLineSeries("mean", seriesColor(0), 2.0);
  attach(m_fitness, m_mean, m_genAxis, m_fAxis);
  m_best = createLineSeries("best so far", seriesColor(3), 2.5);
  m_best->setPointsVisible(true);
  attach(m_fitness, m_best, m_genAxis, m_fAxis);
  styleChart(m_fitness, tr("Fitness per generation"));

  // G against D of every walk, one series per generation (its colour along the ramp).
  m_scatter = new QChart;
  m_dAxis = new QValueAxis;
  m_dAxis->setTitleText("distance D (m)");
  m_gAxis = new QValueAxis;
  m_gAxis->setTitleText("instability G (rad/s)");
  m_scatter->addAxis(m_dAxis, Qt::AlignBottom);
  m_scatter->addAxis(m_gAxis, Qt::AlignLeft);
  m_championSeries = new QScatterSeries;
  m_championSeries->setName("champion");
  m_championSeries->setMarkerShape(QScatterSeries::MarkerShapeStar);
  m_championSeries->setMarkerSize(18.0);
  m_championSeries->setColor(QColor(220, 20, 60));
  m_championSeries->setBorderColor(QColor(220, 20, 60).darker(130));
  attach(m_scatter, m_championSeries, m_dAxis, m_gAxis);
  // Hollow, in the champion's colour: where the champion lands at the reference step.
  m_referenceSeries = new QScatterSeries;
  m_referenceSeries->setName("at the reference step");
  m_referenceSeries->setMarkerShape(QScatterSeries::MarkerShapeStar);
  m_referenceSeries->setMarkerSize(18.0);
  m_referenceSeries->setColor(Qt::transparent);
  m_referenceSeries->setPen(QPen(QColor(220, 20, 60), 2.0));
  attach(m_scatter, m_referenceSeries, m_dAxis, m_gAxis);
  m_selectedSeries = new QScatterSeries;
  m_selectedSeries->setName("selected");
  m_selectedSeries->setMarkerShape(QScatterSeries::MarkerShapeCircle);
  m_selectedSeries->setMarkerSize(16.0);
  m_selectedSeries->setColor(Qt::transparent);
  m_selectedSeries->setBorderColor(Qt::black);
  m_selectedSeries->setPen(QPen(Qt::black, 2.0));
  attach(m_scatter, m_selectedSeries, m_dAxis, m_gAxis);
  for (QLegendMarker* m : m_scatter->legend()->markers(m_selectedSeries)) m->setVisible(false);
  // The front: a dark step line through its walks, drawn as large orange dots (a colour the
  // generations' ramp does not have); a click on one replays that walk.
  m_frontLine = createLineSeries("front", frontLineColor(), 2.0);
  attach(m_scatter, m_frontLine, m_dAxis, m_gAxis);
  m_frontSeries = new QScatterSeries;
  m_frontSeries->setName("front walks");
  m_frontSeries->setMarkerSize(10.0);
  m_frontSeries->setColor(frontDotColor());
  m_frontSeries->setBorderColor(frontLineColor());
  attach(m_scatter, m_frontSeries, m_dAxis, m_gAxis);
  connect(m_frontSeries, &QScatterSeries::clicked, this, [this](const QPointF& p) {
    // The front walk drawn nearest (the series' points are frontWalks() in order), each axis
    // scaled by its range: a front walk, not another walk under its dot.
    const double sx = std::max(1e-9, m_dAxis->max() - m_dAxis->min());
    const double sy = std::max(1e-9, m_gAxis->max() - m_gAxis->min());
    std::size_t best = 0;
    double bestSquared = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m_frontWalks.size(); ++i) {
      const double dx = (m_frontWalks[i].distance - p.x()) / sx,
                   dy = (m_frontWalks[i].instability - p.y()) / sy;
      if (dx * dx + dy * dy < bestSquared) std::tie(best, bestSquared) = std::pair{i, dx * dx + dy * dy};
    }
    selectFrontWalk(best);
  });
  styleChart(m_scatter, tr("Instability against distance"));
  m_scatter->legend()->setAlignment(Qt::AlignRight);
  // A point smaller than the figures' legend: on screen the panel is narrow (400 px at 1280).
  QFont legendFont = m_scatter->legend()->font();
  legendFont.setPointSize(9);
  m_scatter->legend()->setFont(legendFont);

  m_fitnessView = new QChartView(m_fitness);
  m_fitnessView->setRenderHint(QPainter::Antialiasing);
  // The front's hypervolume per generation: a tab beside the fitness chart, so that both keep
  // the upper half of the narrow panel.
  m_hypervolume = createHypervolumeChart({}, TradeoffRule{}, 1, tr("Front hypervolume"));
  m_hypervolumeView = new QChartView(m_hypervolume);
  m_hypervolumeView->setObjectName("hypervolumeView");
  m_hypervolumeView->setRenderHint(QPainter::Antialiasing);
  m_upperTabs = new QTabWidget;
  m_upperTabs->setObjectName("chartTabs");
  m_upperTabs->setDocumentMode(true);
  m_upperTabs->addTab(m_fitnessView, tr("Fitness"));
  m_upperTabs->addTab(m_hypervolumeView, tr("Front hypervolume"));
  // A co-design run's body as it evolves: the champion's design per generation (its tab shown
  // only for such a run).
  m_design = createDesignChart({}, RobotSpec{}, 1, tr("Champion's design"));
  m_designView = new QChartView(m_design);
  m_designView->setObjectName("designView");
  m_designView->setRenderHint(QPainter::Antialiasing);
  m_upperTabs->addTab(m_designView, tr("Design"));
  m_upperTabs->setTabVisible(kDesignTab, false);
  m_scatterView = new QChartView(m_scatter);
  m_scatterView->setObjectName("scatterView");
  m_scatterView->setRenderHint(QPainter::Antialiasing);
  // Hover is found here, from the pointer's distance to the points drawn (the series' own hover
  // signal needs the pointer on a 7-px marker itself).
  m_scatterView->viewport()->setMouseTracking(true);
  m_scatterView->viewport()->installEventFilter(this);
  // Both charts at once, one above the other: watching both grow is the point.
  m_splitter = new QSplitter(Qt::Vertical);
  m_scatterView->installEventFilter(this);  // (its width places the legend)
  m_legendStrip = new LegendStrip;
  auto* scatterBox = new QWidget;
  auto* scatterLayout = new QVBoxLayout(scatterBox);
  scatterLayout->setContentsMargins(0, 0, 0, 0);
  scatterLayout->setSpacing(0);
  scatterLayout->addWidget(m_scatterView, 1);
  scatterLayout->addWidget(m_legendStrip);
  m_splitter->addWidget(m_upperTabs);
  m_splitter->addWidget(scatterBox);
  m_splitter->setChildrenCollapsible(false);
  // Half the height each: the scatter's box (its legend under it) would otherwise ask for more
  // and squeeze the fitness chart to a strip at 1280 × 800.
  m_splitter->setStretchFactor(0, 1);
  m_splitter->setStretchFactor(1, 1);
  m_splitter->setSizes({1, 1});
  // A published batch's figures take the charts' place (figures from its files, no data).
  auto* figures = new QSplitter(Qt::Vertical);
  m_fitnessFigure = new FigureView;
  m_fitnessFigure->setObjectName("fitnessFigure");
  m_championsFigure = new FigureView;
  m_championsFigure->setObjectName("championsFigure");
  figures->addWidget(m_fitnessFigure);
  figures->addWidget(m_championsFigure);
  figures->setChildrenCollapsible(false);
  m_pages = new QStackedWidget;
  m_pages->addWidget(m_splitter);
  m_pages->addWidget(figures);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_pages);
  clear(1, {});
  placeLegend();
}

ChartsPanel::~ChartsPanel() {
  // The run charts may be off their views while a batch is shown: give them back to be deleted.
  showRunCharts();
}

void ChartsPanel::showRunCharts() {
  m_pages->setCurrentIndex(0);
  m_upperTabs->setTabVisible(kHypervolumeTab, true);
  m_upperTabs->setTabVisible(kDesignTab, m_designGenes > 0);
  if (!m_batchFitness && !m_compareFitness) return;
  // setChart deletes nothing; the batch's (or comparison's) charts go with their data.
  m_fitnessView->setChart(m_fitness);
  m_scatterView->setChart(m_scatter);
  delete m_batchFitness;
  delete m_batchChampions;
  delete m_compareFitness;
  delete m_compareScatter;
  m_batchFitness = m_batchChampions = m_compareFitness = m_compareScatter = nullptr;
  m_batch.reset();
  m_comparison.reset();
  placeLegend();
}

bool ChartsPanel::showComparison(const QStringList& dirs, const QStringList& names, QString* error) {
  auto c = std::make_unique<Comparison>();
  try {
    for (qsizetype r = 0; r < dirs.size(); ++r) {
      const std::string folder = dirs[r].toStdString();
      readRunFolderInfo(folder);  // (a run folder, or the reason it is none)
      if (!QFileInfo::exists(QDir(dirs[r]).filePath(run_files::kGenerations)))
        throw InputError(folder + ": no " + run_files::kGenerations + " (nothing to compare)");
      std::vector<GenerationStats> log;
      for (const GenerationRow& row : readGenerationLog(folder)) log.push_back(row.stats);
      c->logs.push_back(std::move(log));
      c->names.push_back(names.value(r, QFileInfo(dirs[r]).fileName()));
      // (A published run leaves its walk log out: its walks are not drawn.)
      if (QFileInfo::exists(QDir(dirs[r]).filePath(run_files::kIndividuals)))
        for (const WalkRow& row : readWalkLog(folder)) {
          const WalkRecord w = walkRecordOf(row);
          c->walks.push_back({w.distance, w.instability, static_cast<int>(r)});
        }
    }
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  showRunCharts();
  // Short titles (the panel is narrow): the runs' names are in the legends and the Runs panel.
  c->fitnessTitle = tr("Fitness: best (solid), mean (dashed)");
  c->scatterTitle = tr("Instability against distance: %1 runs").arg(c->names.size());
  m_compareFitness = createComparisonFitnessChart(c->logs, c->names, c->fitnessTitle);
  m_compareScatter = createCategoryScatterChart(c->walks, c->names, c->scatterTitle);
  // Below the plot: the panel is narrow, and two names fit in a row.
  m_compareScatter->legend()->setAlignment(Qt::AlignBottom);
  const QStringList all(c->names.begin(), c->names.end());
  const QStringList labels = distinguishingLabels(all);
  labelMarkers(m_compareFitness, all, labels);
  labelMarkers(m_compareScatter, all, labels);
  // A published run has no walk log: no entry for its walks (none are drawn).
  for (QAbstractSeries* s : m_compareScatter->series())
    if (auto* xy = qobject_cast<QXYSeries*>(s); xy && xy->count() == 0)
      for (QLegendMarker* m : m_compareScatter->legend()->markers(xy)) m->setVisible(false);
  m_comparison = std::move(c);
  m_fitnessView->setChart(m_compareFitness);
  m_scatterView->setChart(m_compareScatter);
  hideHypervolumeTab(m_upperTabs);  // (of one run)
  placeLegend();                    // (the comparison's own legend, under its plot)
  return true;
}

void ChartsPanel::showBatch(const BatchReport& report) {
  showRunCharts();
  m_batch = std::make_unique<BatchReport>(report);
  const QString name = QFileInfo(QString::fromStdString(report.dir)).fileName();
  m_batchFitness =
      createFitnessBoxPlotChart(report.experiments, tr("Champions' F per experiment — %1").arg(name));
  // Upright experiment labels: a dozen of them side by side do not fit a narrow panel.
  for (QAbstractAxis* axis : m_batchFitness->axes(Qt::Horizontal))
    if (auto* categories = qobject_cast<QBarCategoryAxis*>(axis)) categories->setLabelsAngle(-90);
  m_batchChampions =
      createChampionsChart(report, tr("Champions: instability against distance — %1").arg(name));
  m_fitnessView->setChart(m_batchFitness);
  m_scatterView->setChart(m_batchChampions);
  hideHypervolumeTab(m_upperTabs);  // (of one run)
  placeLegend();
}

void ChartsPanel::showBatchFigures(const PublishedBatch& batch) {
  showRunCharts();
  m_fitnessFigure->setFigure(batch.fitnessFigure);
  m_championsFigure->setFigure(batch.championsFigure);
  m_pages->setCurrentIndex(1);
}

QStringList ChartsPanel::shownFigures() const {
  if (m_pages->currentIndex() != 1) return {};
  QStringList out;
  for (const FigureView* f : {m_fitnessFigure, m_championsFigure})
    if (!f->figure().isEmpty()) out << f->figure();
  return out;
}

int ChartsPanel::batchBoxCount() const {
  int n = 0;
  if (m_batch)
    for (const ExperimentRecord& e : m_batch->experiments) n += e.runs.empty() ? 0 : 1;
  return n;
}

int ChartsPanel::batchChampionCount() const {
  int n = 0;
  if (m_batch)
    for (const ExperimentRecord& e : m_batch->experiments) n += static_cast<int>(e.runs.size());
  return n;
}

void ChartsPanel::clear(int generations, const QString& title) {
  showRunCharts();
  m_expectedGenerations = std::max(1, generations);
  m_title = title;
  m_log.clear();
  m_walks.clear();
  m_plotTimer->stop();
  m_provisional = m_plotted = 0;
  m_champion.reset();
  m_reference.reset();
  for (QLineSeries* s : {m_best, m_mean, m_lower, m_upper}) s->clear();
  for (QScatterSeries* s : m_generationSeries) {
    m_scatter->removeSeries(s);
    delete s;
  }
  m_generationSeries.clear();
  m_championSeries->clear();
  m_referenceSeries->clear();
  m_selectedSeries->clear();
  m_frontRule.reset();
  m_frontLog.reset();
  setDesignRobot(std::nullopt);
  m_frontRows.clear();
  m_rowsAhead.clear();
  m_recordedGeneration = -1;
  m_frontProblem.clear();
  updateFront();
  m_fitness->setTitle(title.isEmpty() ? tr("Fitness per generation")
                                      : tr("Fitness per generation — %1").arg(title));
  m_scatter->setTitle(title.isEmpty() ? tr("Instability against distance")
                                      : tr("Instability against distance — %1").arg(title));
  fitAxes();
}

void ChartsPanel::addGeneration(const GenerationStats& s) {
  m_log.push_back(s);
  m_best->append(s.generation, s.best);
  m_mean->append(s.generation, s.mean);
  m_lower->append(s.generation, s.min);
  m_upper->append(s.generation, s.max);
  if (s.generation + 1 > m_expectedGenerations) m_expectedGenerations = s.generation + 1;
  fitAxes();
}

QScatterSeries* ChartsPanel::seriesForGeneration(int generation) {
  if (static_cast<int>(m_generationSeries.size()) > generation)
    return m_generationSeries[static_cast<std::size_t>(generation)];
  while (static_cast<int>(m_generationSeries.size()) <= generation) {
    auto* s = new QScatterSeries;
    s->setMarkerSize(7.0);
    m_scatter->addSeries(s);
    s->attachAxis(m_dAxis);
    s->attachAxis(m_gAxis);
    connect(s, &QScatterSeries::clicked, this, [this](const QPointF& p) { selectNearest(p.x(), p.y()); });
    m_generationSeries.push_back(s);
  }
  styleGenerations();
  return m_generationSeries[static_cast<std::size_t>(generation)];
}

void ChartsPanel::styleGenerations() {
  const int groups = static_cast<int>(m_generationSeries.size());
  const int buckets = std::min(groups, 8);
  for (int g = 0; g < groups; ++g) {
    const GroupBucket bucket = groupBucket(g, groups, buckets);
    QScatterSeries* s = m_generationSeries[static_cast<std::size_t>(g)];
    const QColor c = rampColor(bucket.index, buckets);
    s->setColor(c);
    s->setBorderColor(c.darker(130));
    s->setName(bucket.first == bucket.last
                   ? QStringLiteral("generation %1").arg(bucket.first)
                   : QStringLiteral("generation %1–%2").arg(bucket.first).arg(bucket.last));
    // (The legend's label is short, "gen 3–4": the series keeps the exported figure's name.)
    const QString label = bucket.first == bucket.last ? tr("gen %1").arg(bucket.first)
                                                      : tr("gen %1–%2").arg(bucket.first).arg(bucket.last);
    for (QLegendMarker* m : m_scatter->legend()->markers(s)) {
      m->setVisible(g == bucket.first);
      m->setLabel(label);
    }
  }
}

void ChartsPanel::updateLegends() {
  const auto show = [](QChart* chart, QAbstractSeries* s, bool on, const QString& label) {
    for (QLegendMarker* m : chart->legend()->markers(s)) {
      m->setVisible(on);  // (isVisible() is false in a hidden chart whatever was asked: no test here)
      if (!label.isEmpty() && m->label() != label) m->setLabel(label);
    }
  };
  const bool fitness = m_best->count() > 0;
  for (QAbstractSeries* s : m_fitness->series()) show(m_fitness, s, fitness, {});
  // Short: the champion's F and the reference step are in the series' names, the hover tip and
  // the status bar; a long entry here took half the scatter's width at 1280 px.
  show(m_scatter, m_championSeries, m_championSeries->count() > 0, tr("champion"));
  show(m_scatter, m_referenceSeries, m_referenceSeries->count() > 0, tr("reference"));
  const QString front = frontName(static_cast<qsizetype>(m_frontWalks.size()));
  show(m_scatter, m_frontLine, !m_frontWalks.empty(), front);
  show(m_scatter, m_frontSeries, false, {});
  // The same entries for the legend in rows: a bunch's first generation carries its entry.
  QList<LegendStrip::Entry> entries;
  const int groups = static_cast<int>(m_generationSeries.size());
  const int buckets = std::min(groups, 8);
  for (int g = 0; g < groups; ++g)
    if (const GroupBucket bucket = groupBucket(g, groups, buckets); g == bucket.first)
      for (QLegendMarker* m : m_scatter->legend()->markers(m_generationSeries[static_cast<std::size_t>(g)]))
        entries.append({m->label(), rampColor(bucket.index, buckets), false, false});
  const QColor champion(220, 20, 60);
  if (m_championSeries->count() > 0) entries.append({tr("champion"), champion, true, false});
  if (m_referenceSeries->count() > 0) entries.append({tr("reference"), champion, true, true});
  if (!m_frontWalks.empty()) entries.append({front, frontDotColor(), false, false});
  m_legendStrip->setEntries(entries);
}

void ChartsPanel::placeLegend() {
  const bool rows = m_scatterView->chart() == m_scatter && m_scatterView->width() < kSideLegendMinWidth;
  m_scatter->legend()->setVisible(!rows);
  m_legendStrip->setVisible(rows);
}

bool ChartsPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == m_scatterView && event->type() == QEvent::Resize) placeLegend();
  if (watched == m_scatterView->viewport()) {
    if (event->type() == QEvent::MouseMove)
      showWalkTip(static_cast<QMouseEvent*>(event)->position().toPoint());
    else if (event->type() == QEvent::Leave)
      QToolTip::hideText();
  }
  return QWidget::eventFilter(watched, event);
}

void ChartsPanel::showWalkTip(const QPoint& pos) {
  if (m_scatterView->chart() != m_scatter) return;  // a batch is shown
  // The walks drawn: all but the newest provisional ones, not plotted yet.
  const std::size_t drawn = m_walks.size() - static_cast<std::size_t>(m_provisional - m_plotted);
  const WalkRecord* best = nullptr;
  double bestSquared = kHoverRadiusPx * kHoverRadiusPx;
  for (std::size_t i = 0; i < drawn; ++i) {
    const WalkRecord& w = m_walks[i];
    const QPointF at = m_scatterView->mapFromScene(m_scatter->mapToScene(
        m_scatter->mapToPosition(QPointF(w.distance, w.instability), m_championSeries)));
    const QPointF d = at - QPointF(pos);
    if (const double squared = QPointF::dotProduct(d, d); squared <= bestSquared)
      std::tie(best, bestSquared) = std::pair{&w, squared};
  }
  QWidget* viewport = m_scatterView->viewport();
  if (best)
    QToolTip::showText(viewport->mapToGlobal(pos), walkText(*best), viewport);
  else
    QToolTip::hideText();
}

void ChartsPanel::addWalk(const WalkRecord& walk) {
  if (walk.generation < 0) return;
  m_walks.push_back(walk);
  ++m_provisional;
  if (!m_plotTimer->isActive()) m_plotTimer->start();
}

void ChartsPanel::plotProvisionalWalks() {
  if (m_plotted == m_provisional) return;
  // Provisional walks are one generation's: one append for the bunch.
  QList<QPointF> points;
  for (std::size_t i = m_walks.size() - (m_provisional - m_plotted); i < m_walks.size(); ++i)
    points.append(QPointF(m_walks[i].distance, m_walks[i].instability));
  seriesForGeneration(m_walks.back().generation)->append(points);
  m_plotted = m_provisional;
  fitAxes();
}

bool ChartsPanel::isProvisional(int generation, int index) const {
  return std::any_of(m_walks.end() - m_provisional, m_walks.end(),
                     [&](const WalkRecord& w) { return w.generation == generation && w.index == index; });
}

void ChartsPanel::discardProvisionalWalks() {
  // Provisional walks are the newest ones, one generation's, in the order they finished; the
  // first m_plotted of them are the last points of their generation's series.
  m_plotTimer->stop();
  m_walks.resize(m_walks.size() - (m_provisional - m_plotted));
  for (; m_plotted > 0; --m_plotted) {
    QScatterSeries* s = seriesForGeneration(m_walks.back().generation);
    s->removePoints(s->count() - 1, 1);
    m_walks.pop_back();
  }
  m_provisional = 0;
}

void ChartsPanel::addWalks(const QVector<WalkRecord>& walks) {
  addWalkPoints(walks);
  int recorded = m_recordedGeneration;
  for (const WalkRecord& w : walks) recorded = std::max(recorded, w.generation);
  if (!m_frontLog || recorded == m_recordedGeneration) {
    m_recordedGeneration = recorded;
    return;
  }
  takeFollowedRows(recorded);
  updateFront();
}

void ChartsPanel::followRunFolder(const QString& dir) {
  // Read from the start: a resumed run's earlier generations are in the log too.
  m_frontRows.clear();
  m_rowsAhead.clear();
  m_frontProblem.clear();
  try {
    const RunConfig config = readRunConfig(dir.toStdString());
    m_frontRule = tradeoffRule(config.setup);
    setDesignRobot(config.setup.robot);
    m_frontLog = std::make_unique<WalkLogReader>(dir.toStdString());
  } catch (const std::exception& e) {
    m_frontRule.reset();
    setDesignRobot(std::nullopt);
    m_frontLog.reset();
    m_frontProblem = QString::fromUtf8(e.what());
  }
  if (m_frontLog) takeFollowedRows(m_recordedGeneration);
  updateFront();
}

void ChartsPanel::takeFollowedRows(int generation) {
  m_recordedGeneration = generation;
  try {
    for (WalkRow& row : m_frontLog->readNew()) {
      keepDesignGenes(row);
      m_rowsAhead.push_back(std::move(row));
    }
  } catch (const std::exception& e) {
    // A log that does not read (yet, or any more): the front stays as it was, and says why.
    m_frontProblem = QString::fromUtf8(e.what());
  }
  // Rows of a generation not yet shown wait for it: the front is of the walks on the scatter.
  const auto later = std::stable_partition(m_rowsAhead.begin(), m_rowsAhead.end(),
                                           [&](const WalkRow& r) { return r.generation <= generation; });
  std::move(m_rowsAhead.begin(), later, std::back_inserter(m_frontRows));
  m_rowsAhead.erase(m_rowsAhead.begin(), later);
}

void ChartsPanel::updateFront() {
  std::vector<WalkResult> walks;
  walks.reserve(m_frontRows.size());
  for (const WalkRow& row : m_frontRows) walks.push_back(row.walk);
  m_frontWalks.clear();
  std::vector<GenerationHypervolume>& growth = m_growth;
  growth.clear();
  if (m_frontRule) {
    for (std::size_t i : tradeoffFront(walks, *m_frontRule))
      m_frontWalks.push_back(walkRecordOf(m_frontRows[i]));
    growth = hypervolumeByGeneration(m_frontRows, *m_frontRule);
  }
  std::ranges::sort(m_frontWalks, {}, &WalkRecord::distance);
  QList<QPointF> points;
  for (const WalkRecord& w : m_frontWalks) points.append(QPointF(w.distance, w.instability));
  m_frontSeries->replace(points);
  m_frontLine->replace(frontStepPoints(points));
  // The hypervolume chart is a few dozen points: drawn anew, by the figures' code.
  replaceChart(m_hypervolumeView, m_hypervolume,
               createHypervolumeChart(
                   growth, m_frontRule.value_or(TradeoffRule{}), std::max(1, m_expectedGenerations - 1),
                   m_title.isEmpty() ? tr("Front hypervolume") : tr("Front hypervolume — %1").arg(m_title)));
  const TradeoffRule rule = m_frontRule.value_or(TradeoffRule{});
  m_hypervolumeView->setToolTip(
      tr("The area of the (D, G) plane the front of the walks so far dominates, up to the reference point "
         "D = 0 m, G = %1 rad/s. A walk is on the front when it completed with |B − L/2| ≤ %2 (L = %3 legs) "
         "and no such walk went further with less instability.")
          .arg(rule.referenceInstability)
          .arg(rule.contactTolerance)
          .arg(rule.legCount));
  updateDesign();
  raiseOverlays();
  updateLegends();
}

void ChartsPanel::raiseOverlays() {
  for (QAbstractSeries* s : std::initializer_list<QAbstractSeries*>{m_frontLine, m_frontSeries,
                                                                    m_championSeries, m_referenceSeries}) {
    m_scatter->removeSeries(s);
    m_scatter->addSeries(s);
    s->attachAxis(m_dAxis);
    s->attachAxis(m_gAxis);
  }
}

void ChartsPanel::addWalkPoints(const QVector<WalkRecord>& walks) {
  // The usual case of a live run: the recorded rows are the provisional walks in row order, with
  // the same figures. Then the points stay (drawing them again would cost the run walks/s) and
  // only the list takes the rows' order.
  const std::size_t first = m_walks.size() - static_cast<std::size_t>(m_provisional);
  const bool same =
      m_provisional == walks.size() &&
      std::is_permutation(walks.begin(), walks.end(), m_walks.begin() + static_cast<std::ptrdiff_t>(first),
                          [](const WalkRecord& a, const WalkRecord& b) {
                            return a.generation == b.generation && a.index == b.index &&
                                   a.distance == b.distance && a.instability == b.instability;
                          });
  if (same && m_provisional > 0) {
    plotProvisionalWalks();
    m_plotTimer->stop();
    std::copy(walks.begin(), walks.end(), m_walks.begin() + static_cast<std::ptrdiff_t>(first));
    m_provisional = m_plotted = 0;
    return;
  }
  discardProvisionalWalks();
  // One append per generation's series: a point at a time would redraw for each.
  std::map<int, QList<QPointF>> points;
  for (const WalkRecord& w : walks) {
    if (w.generation < 0) continue;
    m_walks.push_back(w);
    points[w.generation].append(QPointF(w.distance, w.instability));
  }
  for (const auto& [generation, list] : points) seriesForGeneration(generation)->append(list);
  raiseOverlays();  // (the front and the champion's stars on top)
  fitAxes();
}

void ChartsPanel::setChampion(const WalkRecord& champion) {
  m_champion = champion;
  m_championSeries->clear();
  m_championSeries->append(champion.distance, champion.instability);
  m_championSeries->setName(QStringLiteral("champion (F %1)").arg(champion.fitness, 0, 'f', 3));
  fitAxes();
}

void ChartsPanel::setReferenceCheck(double timeStep, const WalkRecord& reference) {
  m_referenceSeries->clear();
  m_referenceSeries->append(reference.distance, reference.instability);
  m_referenceSeries->setName(tr("at dt %1 s (F %2)").arg(timeStep).arg(reference.fitness, 0, 'f', 3));
  // Both stars inside the axes, even when the reference walk went further than any walk of the run.
  m_reference = reference;
  fitAxes();
}

int ChartsPanel::referencePointCount() const { return m_referenceSeries->count(); }

QString ChartsPanel::referenceName() const { return m_referenceSeries->name(); }

int ChartsPanel::fitnessPointCount() const { return m_best->count(); }

int ChartsPanel::scatterPointCount() const {
  int n = 0;
  for (const QScatterSeries* s : m_generationSeries) n += s->count();
  return n;
}

const WalkRecord* ChartsPanel::nearest(double distance, double instability) const {
  // Nearest in screen-like units: each axis scaled by its range.
  const double sx = std::max(1e-9, m_dAxis->max() - m_dAxis->min());
  const double sy = std::max(1e-9, m_gAxis->max() - m_gAxis->min());
  const WalkRecord* best = nullptr;
  double bestD = std::numeric_limits<double>::infinity();
  for (const WalkRecord& w : m_walks) {
    const double dx = (w.distance - distance) / sx, dy = (w.instability - instability) / sy;
    const double d = dx * dx + dy * dy;
    if (d < bestD) std::tie(best, bestD) = std::pair{&w, d};
  }
  return best;
}

void ChartsPanel::selectNearest(double distance, double instability) {
  if (const WalkRecord* w = nearest(distance, instability)) selectWalk(*w);
}

void ChartsPanel::selectWalk(const WalkRecord& w) {
  m_selectedSeries->clear();
  m_selectedSeries->append(w.distance, w.instability);
  emit walkSelected(w.generation, w.index);
}

void ChartsPanel::selectFrontWalk(std::size_t i) {
  if (i < m_frontWalks.size()) selectWalk(m_frontWalks[i]);
}

QList<QPointF> ChartsPanel::frontPoints() const { return m_frontSeries->points(); }

QList<QPointF> ChartsPanel::frontLinePoints() const { return m_frontLine->points(); }

QString ChartsPanel::frontLabel() const {
  // What the legend shows: its marker's label, when the marker is on.
  if (m_frontWalks.empty()) return {};
  const QList<QLegendMarker*> markers = m_scatter->legend()->markers(m_frontLine);
  return markers.isEmpty() ? QString() : markers.front()->label();
}

QList<QPointF> ChartsPanel::hypervolumePoints() const {
  for (QAbstractSeries* s : m_hypervolume->series())
    if (s->objectName() == "hypervolume") return static_cast<QLineSeries*>(s)->points();
  return {};
}

QString ChartsPanel::hypervolumeName() const {
  const QList<QAbstractSeries*> series = m_hypervolume->series();
  return series.isEmpty() ? QString() : series.front()->name();
}

QString ChartsPanel::hypervolumeAxisText() const {
  const QList<QAbstractAxis*> axes = m_hypervolume->axes(Qt::Vertical);
  return axes.isEmpty() ? QString() : axes.front()->titleText();
}

void ChartsPanel::showHypervolumeTab(bool on) {
  m_upperTabs->setCurrentIndex(on ? kHypervolumeTab : kFitnessTab);
}

void ChartsPanel::setDesignRobot(std::optional<RobotSpec> robot) {
  m_designSpec = std::move(robot);
  m_designGenes = m_designSpec ? orderedDesignRanges(*m_designSpec).size() : 0;
}

void ChartsPanel::keepDesignGenes(WalkRow& row) const {
  // The front needs the figures only, the design chart the design genes (first in the genome):
  // the gait's genes of 5050 walks are 1 MB.
  row.genes.resize(std::min(row.genes.size(), m_designGenes));
}

void ChartsPanel::updateDesign() {
  std::vector<GenerationDesign> history;
  try {
    history = championDesignByGeneration(m_frontRows, m_designGenes);
  } catch (const InputError& e) {
    m_frontProblem = QString::fromUtf8(e.what());  // a log that is not this robot's
  }
  m_designHistory = std::move(history);
  replaceChart(
      m_designView, m_design,
      createDesignChart(
          m_designHistory, m_designSpec.value_or(RobotSpec{}), std::max(1, m_expectedGenerations - 1),
          m_title.isEmpty() ? tr("Champion's design") : tr("Champion's design — %1").arg(m_title)));
  QStringList ranges;
  if (m_designSpec)
    for (const DesignRange& r : orderedDesignRanges(*m_designSpec))
      ranges << designRangeText(*m_designSpec, r);
  m_designView->setToolTip(
      tr("The design of the champion so far, per generation: each design dimension's value as its place in "
         "its range (0 % its least, 100 % its most).\n%1")
          .arg(ranges.join('\n')));
  const bool shown = m_designGenes > 0 && !m_batch && !m_comparison;
  if (!shown && m_upperTabs->currentIndex() == kDesignTab) m_upperTabs->setCurrentIndex(kFitnessTab);
  m_upperTabs->setTabVisible(kDesignTab, shown);
}

bool ChartsPanel::designTabShown() const { return m_upperTabs->isTabVisible(kDesignTab); }

void ChartsPanel::showDesignTab() {
  if (designTabShown()) m_upperTabs->setCurrentIndex(kDesignTab);
}

QStringList ChartsPanel::designLineNames() const {
  QStringList names;
  for (QAbstractSeries* s : m_design->series()) names << s->name();
  return names;
}

QList<QPointF> ChartsPanel::designPoints(const std::string& dimension) const {
  for (QAbstractSeries* s : m_design->series())
    if (s->objectName() == QString::fromStdString("design:" + dimension))
      return static_cast<QLineSeries*>(s)->points();
  return {};
}

void ChartsPanel::fitAxes() {
  // Fitness: generation 0..expected-1, F fitted to min..max with a margin.
  setGenerationRange(m_genAxis, m_expectedGenerations - 1);  // as the exported figure
  double lo = 0.0, hi = 0.0;
  for (const GenerationStats& s : m_log) {
    lo = std::min({lo, s.min, s.mean});
    hi = std::max({hi, s.max, s.best});
  }
  const double mf = hi > lo ? 0.05 * (hi - lo) : 0.5;
  setRoundTicks(m_fAxis, lo - mf, hi + mf);
  // Scatter: every walk and both stars, with a margin.
  double x0 = 0, x1 = 0, y1 = 0;
  const auto include = [&](const WalkRecord& w) {
    x0 = std::min(x0, w.distance);
    x1 = std::max(x1, w.distance);
    y1 = std::max(y1, w.instability);
  };
  for (const WalkRecord& w : m_walks) include(w);
  if (m_champion) include(*m_champion);
  if (m_reference) include(*m_reference);
  const double mx = x1 > x0 ? 0.05 * (x1 - x0) : 0.5;
  setRoundTicks(m_dAxis, x0 - mx, x1 + mx);
  setRoundTicks(m_gAxis, 0.0, y1 > 0 ? 1.05 * y1 : 1.0);
  updateLegends();  // (every change of the data comes through here)
}

QChart* ChartsPanel::createFitnessFigure() const {
  if (m_comparison)
    return createComparisonFitnessChart(m_comparison->logs, m_comparison->names, m_comparison->fitnessTitle);
  if (m_batch) return createFitnessBoxPlotChart(m_batch->experiments, m_batchFitness->title());
  if (m_upperTabs->currentIndex() == kHypervolumeTab)  // (the upper chart shown)
    return createHypervolumeChart(m_growth, m_frontRule.value_or(TradeoffRule{}),
                                  std::max(1, m_expectedGenerations - 1), m_hypervolume->title());
  if (m_upperTabs->currentIndex() == kDesignTab)
    return createDesignChart(m_designHistory, m_designSpec.value_or(RobotSpec{}),
                             std::max(1, m_expectedGenerations - 1), m_design->title());
  return createFitnessChart(m_log, m_fitness->title());
}

QChart* ChartsPanel::createScatterFigure() const {
  if (m_comparison)
    return createCategoryScatterChart(m_comparison->walks, m_comparison->names, m_comparison->scatterTitle);
  if (m_batch) return createChampionsChart(*m_batch, m_batchChampions->title());
  std::vector<WalkPoint> points;
  for (const WalkRecord& w : m_walks) points.push_back({w.distance, w.instability, w.generation});
  std::optional<WalkPoint> champion;
  if (m_champion) champion = WalkPoint{m_champion->distance, m_champion->instability, m_champion->generation};
  QChart* chart = createScatterChart(points, "generation", m_scatter->title(), champion);
  addFrontToChart(chart, frontPoints());  // (over the walks, as on screen)
  return chart;
}

bool ChartsPanel::showRunFolder(const QString& dir, QString* error) {
  std::vector<GenerationRow> log;
  std::vector<WalkRow> rows;
  RunFolderInfo info;
  try {
    // A published run may leave out its logs (the walk log is large): the charts show what it has.
    const std::string folder = dir.toStdString();
    info = readRunFolderInfo(folder);
    if (QFileInfo::exists(QDir(dir).filePath(run_files::kGenerations))) log = readGenerationLog(folder);
    if (QFileInfo::exists(QDir(dir).filePath(run_files::kIndividuals))) rows = readWalkLog(folder);
  } catch (const std::exception& e) {
    *error = QString::fromUtf8(e.what());
    return false;
  }
  std::vector<WalkRecord> walks;
  for (const WalkRow& row : rows) walks.push_back(walkRecordOf(row));
  clear(static_cast<int>(log.size()),
        QStringLiteral("%1 (%2)").arg(QString::fromStdString(info.config.setup.robot.name),
                                      QFileInfo(dir).fileName()));
  for (const GenerationRow& row : log) addGeneration(row.stats);
  addWalks(QVector<WalkRecord>(walks.begin(), walks.end()));
  m_frontRule = tradeoffRule(info.config.setup);
  setDesignRobot(info.config.setup.robot);
  m_frontRows = std::move(rows);
  for (WalkRow& row : m_frontRows) keepDesignGenes(row);
  updateFront();
  if (const std::optional<WalkRow> champion = championOf(m_frontRows)) setChampion(walkRecordOf(*champion));
  // The champion file: the champion when the walk log is left out, and its walks at the reference
  // steps once it has been checked.
  const QString championFile = QDir(dir).filePath(run_files::kChampion);
  if (QFileInfo::exists(championFile)) {
    try {
      const ChampionFile c = readChampionFile(championFile.toStdString());
      if (m_frontRows.empty()) setChampion(walkRecordOf(c.generation, static_cast<int>(c.index), c.figures));
      if (c.reference) {
        const WalkResult& r = c.reference->reference().result;
        setReferenceCheck(c.reference->reference().timeStep, walkRecordOf(-1, -1, r));
      }
    } catch (const InputError&) {
      // A champion file being written or damaged: the charts show the CSV files only.
    }
  }
  return true;
}

}  // namespace leggen::ui
