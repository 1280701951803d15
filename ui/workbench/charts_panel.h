// The Charts panel: fitness per generation (best so far, mean, min–max band) and instability G
// against distance D of every walk, coloured by generation, with the champion marked. Both grow
// live from the controller's signals, or fill from a run folder. Hover shows a walk's figures;
// a click selects it (for the replay viewport). For a batch folder it shows the batch instead:
// box plots of the champions' F per experiment and the champions' G against D. Two runs can be
// compared: their fitness curves overlaid and their walks side by side, a colour per run.
// Over a run's walks it draws their speed–stability front (leggen/run/tradeoff.h), and beside the
// fitness chart, in a tab, how the front's hypervolume grew per generation; for a co-design run,
// in another, how the champion's design changed.
#pragma once

#include <QList>
#include <QPointF>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

#include "leggen/run/design_history.h"
#include "leggen/run/run_folder.h"
#include "leggen/run/tradeoff.h"
#include "workbench/evolution_types.h"

class QChart;
class QChartView;
class QTabWidget;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
class QSplitter;
class QStackedWidget;
class QTimer;

namespace leggen {
struct BatchReport;
}

namespace leggen::ui {

class FigureView;
class LegendStrip;
struct PublishedBatch;

class ChartsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ChartsPanel(QWidget* parent = nullptr);
  ~ChartsPanel() override;

  /// Empties both charts; `generations` (expected, for the colour ramp) and a title.
  void clear(int generations, const QString& title);
  void addGeneration(const GenerationStats& stats);
  /// One walk as it finishes (live runs): a provisional point, until addWalks brings the
  /// generation's recorded rows, which replace it. Provisional points are drawn in bunches, at
  /// most every kWalkPlotIntervalMs: a redraw per walk cost a live run a fifth of its walks/s.
  void addWalk(const WalkRecord& walk);
  static constexpr int kWalkPlotIntervalMs = 250;
  /// Walks as recorded in individuals.csv (a finished generation, or a run folder). With a run
  /// folder followed, the front and the hypervolume take in the generations recorded.
  void addWalks(const QVector<WalkRecord>& walks);
  /// The run writing `dir` (the live run, from its start): its rule (config.json) and its walk
  /// log, read as addWalks brings each recorded generation, give the front and the hypervolume.
  /// (The walks' outcomes, which the front needs, are in the log, not in the records.) Until the
  /// next clear(); showRunFolder() takes its folder's rows itself.
  void followRunFolder(const QString& dir);
  /// Removes the provisional walks (a generation stopped before it was recorded).
  void discardProvisionalWalks();
  int provisionalWalkCount() const { return m_provisional; }
  /// Whether that walk is shown but its generation not yet recorded (it cannot be replayed yet).
  bool isProvisional(int generation, int index) const;
  void setChampion(const WalkRecord& champion);
  /// The champion walked again at the reference step `timeStep` (s), marked in the scatter beside
  /// the evolved point (D and G of the reference walk), until the next clear().
  void setReferenceCheck(double timeStep, const WalkRecord& reference);
  /// Points of the reference marker (0 or 1), and its legend name.
  int referencePointCount() const;
  QString referenceName() const;

  const std::vector<GenerationStats>& log() const { return m_log; }
  const std::optional<WalkRecord>& champion() const { return m_champion; }
  const std::vector<WalkRecord>& walks() const { return m_walks; }
  /// Points plotted: per generation in the fitness chart (best series), per walk in the scatter.
  int fitnessPointCount() const;
  int scatterPointCount() const;

  /// The walks on the front of the walks recorded so far, D ascending, as the scatter draws them
  /// (its highlighted points), and its step line's corners.
  const std::vector<WalkRecord>& frontWalks() const { return m_frontWalks; }
  QList<QPointF> frontPoints() const;
  QList<QPointF> frontLinePoints() const;
  /// The front's legend label ("front (n walks)"; empty when it is not shown) and the reason
  /// there is none when the folder's rule or log could not be read.
  QString frontLabel() const;
  QString frontProblem() const { return m_frontProblem; }
  /// Selects the i-th walk of frontWalks(), as a click on its point does.
  void selectFrontWalk(std::size_t i);
  /// The hypervolume chart's points (generation, m·rad/s), its line's name and its y axis' title.
  QList<QPointF> hypervolumePoints() const;
  QString hypervolumeName() const;
  QString hypervolumeAxisText() const;
  /// Brings the hypervolume tab (or the fitness tab) to the front.
  void showHypervolumeTab(bool on);

  /// A co-design run's design tab: the champion's design per generation (leggen/run/
  /// design_history.h), a line per design range as its place in the range. Shown only for a run
  /// whose robot has ranges; showDesignTab brings it to the front then.
  bool designTabShown() const;
  void showDesignTab();
  const std::vector<GenerationDesign>& designHistory() const { return m_designHistory; }
  /// The design chart's line names, and the points (generation, %) of `dimension`'s line.
  QStringList designLineNames() const;
  QList<QPointF> designPoints(const std::string& dimension) const;

  /// Shows the run folder `dir` as it is on disk (it may be being written, or published without
  /// its logs): its generations, walks, champion and reference check. Returns false, with the
  /// reason in `error`, when the folder cannot be read.
  bool showRunFolder(const QString& dir, QString* error);

  /// Shows a batch (read by readBatchReport) in place of a run's charts, until the next clear().
  void showBatch(const BatchReport& report);
  /// Compares the run folders `dirs`, named `names`, in place of the charts: their fitness per
  /// generation from generations.csv overlaid (a run's best so far solid, its mean dashed, a
  /// colour per run, a legend entry per run) and their walks' G against D in the runs' colours,
  /// until the next clear(), showBatch() or showRunFolder(). False, with the reason in `error`
  /// and the charts unchanged, when a folder cannot be read or has no generation log.
  bool showComparison(const QStringList& dirs, const QStringList& names, QString* error);
  bool comparing() const { return m_compareFitness != nullptr; }

  /// Shows a published batch's figures (drawn when it was reported) in place of the charts,
  /// until the next clear() or showBatch().
  void showBatchFigures(const PublishedBatch& batch);
  /// The figure files shown in place of the charts (empty while the charts are shown).
  QStringList shownFigures() const;
  bool showingBatch() const { return m_batchFitness != nullptr; }
  /// Boxes in the batch's F chart (experiments with runs), and champions plotted.
  int batchBoxCount() const;
  int batchChampionCount() const;

  /// Fresh charts of the current data, drawn by the report code (ui/charts), for export: the
  /// upper chart (fitness per generation, or the hypervolume when its tab is shown, or the
  /// batch's F per experiment) and the lower one (the walks' scatter with their front, or the
  /// batch's champions).
  QChart* createFitnessFigure() const;
  QChart* createScatterFigure() const;

  /// Selects the walk nearest to (D, G) in chart coordinates, as a click does.
  void selectNearest(double distance, double instability);
  /// Hovering the scatter within this many pixels of a walk's point shows its figures.
  static constexpr int kHoverRadiusPx = 8;
  /// Narrower than this (px), the scatter's legend is in rows under it (legendStrip()), so that
  /// the plot keeps its width; wider, at its right as in the exported figure.
  static constexpr int kSideLegendMinWidth = 520;
  const LegendStrip* legendStrip() const { return m_legendStrip; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 signals:
  void walkSelected(int generation, int index);

 private:
  QScatterSeries* seriesForGeneration(int generation);
  /// The recorded walks' points (addWalks without the front).
  void addWalkPoints(const QVector<WalkRecord>& walks);
  /// The followed log's rows of the generations recorded up to `generation`, into the front.
  void takeFollowedRows(int generation);
  /// Front, step line and hypervolume chart from m_frontRows.
  void updateFront();
  /// The design chart from m_frontRows' design genes.
  void updateDesign();
  /// The run's robot (its design ranges), or none.
  void setDesignRobot(std::optional<RobotSpec> robot);
  void keepDesignGenes(WalkRow& row) const;
  /// The front's series, then the champion's stars, above the generations' points.
  void raiseOverlays();
  void selectWalk(const WalkRecord& walk);
  const WalkRecord* nearest(double distance, double instability) const;
  void fitAxes();
  /// Colours and legend entries of the generations as the exported scatter has them: at most 8
  /// bunches of consecutive generations along the ramp, over the generations shown.
  void styleGenerations();
  /// The tooltip of the walk drawn nearest to `pos` (scatter view pixels), if one is close.
  void showWalkTip(const QPoint& pos);

  void showRunCharts();
  /// Legend entries only for what is drawn: empty charts (no run yet) list nothing, and the
  /// scatter's entries are short, so that its plot keeps its width in a narrow panel.
  void updateLegends();
  /// The scatter's legend at its side or in rows under it, for the width it has now.
  void placeLegend();

  QSplitter* m_splitter = nullptr;
  QStackedWidget* m_pages = nullptr;  // the charts, or a published batch's figures
  FigureView* m_fitnessFigure = nullptr;
  FigureView* m_championsFigure = nullptr;
  std::unique_ptr<BatchReport> m_batch;  // shown when set
  QChart* m_batchFitness = nullptr;      // owned by their views while shown
  QChart* m_batchChampions = nullptr;
  struct Comparison;
  std::unique_ptr<Comparison> m_comparison;  // the runs compared, for the exported figures
  QChart* m_compareFitness = nullptr;        // owned by their views while shown
  QChart* m_compareScatter = nullptr;
  QChart* m_fitness = nullptr;
  QChart* m_scatter = nullptr;
  QChartView* m_fitnessView = nullptr;
  QChartView* m_scatterView = nullptr;
  LegendStrip* m_legendStrip = nullptr;  // the scatter's legend when it is narrow
  QLineSeries* m_best = nullptr;
  QLineSeries* m_mean = nullptr;
  QLineSeries* m_lower = nullptr;
  QLineSeries* m_upper = nullptr;
  QValueAxis* m_genAxis = nullptr;
  QValueAxis* m_fAxis = nullptr;  // round ticks (setRoundTicks)
  QValueAxis* m_dAxis = nullptr;
  QValueAxis* m_gAxis = nullptr;
  std::vector<QScatterSeries*> m_generationSeries;
  QScatterSeries* m_championSeries = nullptr;
  QScatterSeries* m_referenceSeries = nullptr;
  QScatterSeries* m_selectedSeries = nullptr;
  std::vector<GenerationStats> m_log;
  std::vector<WalkRecord> m_walks;
  std::optional<WalkRecord> m_champion;
  std::optional<WalkRecord> m_reference;  // the champion walked at the reference step
  void plotProvisionalWalks();

  // The front: the rule of the run shown, its recorded rows (genes dropped) and, for a run being
  // written, its log read as generations are recorded (rows read ahead of them wait).
  QTabWidget* m_upperTabs = nullptr;  // fitness | hypervolume
  QChartView* m_hypervolumeView = nullptr;
  QChart* m_hypervolume = nullptr;  // rebuilt per generation (a few dozen points)
  QLineSeries* m_frontLine = nullptr;
  QScatterSeries* m_frontSeries = nullptr;
  std::optional<TradeoffRule> m_frontRule;
  std::unique_ptr<WalkLogReader> m_frontLog;
  std::vector<WalkRow> m_frontRows, m_rowsAhead;
  int m_recordedGeneration = -1;
  std::vector<WalkRecord> m_frontWalks;
  std::vector<GenerationHypervolume> m_growth;  // the hypervolume per generation
  std::optional<RobotSpec> m_designSpec;        // the run's robot, with its design ranges
  std::size_t m_designGenes = 0;                // its design genes, first in each walk's genes
  std::vector<GenerationDesign> m_designHistory;
  QChartView* m_designView = nullptr;
  QChart* m_design = nullptr;  // rebuilt per generation, as the hypervolume's
  QString m_frontProblem;

  int m_provisional = 0;  // the last walks of m_walks, not yet recorded
  int m_plotted = 0;      // of those, the first ones already in the scatter
  QTimer* m_plotTimer = nullptr;
  int m_expectedGenerations = 1;
  QString m_title;
};

}  // namespace leggen::ui
