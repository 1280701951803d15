// The charts render to PNG files of the requested size that are not blank, and to SVG files that
// parse as XML, without a display (offscreen platform).
#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QImage>
#include <QPointer>
#include <QXmlStreamReader>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <tuple>

#include "charts/box_plot_chart.h"
#include "charts/chart_export.h"
#include "charts/fitness_chart.h"
#include "charts/scatter_chart.h"
#include "leggen/common/error.h"

namespace leggen::ui {
namespace {

// Pixels that differ from the background (the most common colour).
double inkFraction(const QImage& image) {
  std::map<QRgb, long> counts;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) ++counts[image.pixel(x, y)];
  QRgb background = 0;
  long most = -1;
  for (const auto& [colour, n] : counts)
    if (n > most) std::tie(background, most) = std::pair{colour, n};
  long ink = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) ink += image.pixel(x, y) != background;
  return static_cast<double>(ink) / (image.width() * image.height());
}

bool svgParses(const QString& path, int* elements) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return false;
  QXmlStreamReader xml(&file);
  bool sawSvg = false;
  *elements = 0;
  while (!xml.atEnd()) {
    if (xml.readNext() == QXmlStreamReader::StartElement) {
      ++*elements;
      sawSvg = sawSvg || xml.name() == QStringLiteral("svg");
    }
  }
  return !xml.hasError() && sawSvg;
}

class ChartsTest : public ::testing::Test {
 protected:
  void expectFigure(QChart* chart, const QString& name, QSize size = QSize(640, 400)) {
    const QString dir = QString::fromStdString(::testing::TempDir());
    const QString png = dir + "/" + name + ".png", svg = dir + "/" + name + ".svg";
    exportChart(chart, size, png, svg);
    const QImage image(png);
    ASSERT_FALSE(image.isNull()) << png.toStdString();
    EXPECT_EQ(image.size(), size);
    // Axes, labels, lines and points: a few per cent of the pixels at least, far from all of them.
    const double ink = inkFraction(image);
    EXPECT_GT(ink, 0.02) << name.toStdString();
    EXPECT_LT(ink, 0.6) << name.toStdString();
    int elements = 0;
    EXPECT_TRUE(svgParses(svg, &elements)) << svg.toStdString();
    EXPECT_GT(elements, 20);
  }
};

std::vector<GenerationStats> sampleLog(double offset) {
  std::vector<GenerationStats> log;
  double best = -0.5;
  for (int g = 0; g <= 30; ++g) {
    const double mean = offset + 0.05 * g + 0.2 * std::sin(g);
    best = std::max(best, mean + 0.6);
    log.push_back({g, static_cast<std::size_t>(50 * (g + 1)), best, mean, mean - 0.8, best, 0.3});
  }
  return log;
}

TEST_F(ChartsTest, FitnessPerGeneration) {
  expectFigure(createFitnessChart(sampleLog(0.0), "TetraL3J, Angles: F per generation"), "fitness");
}

TEST_F(ChartsTest, FitnessOverSeedsWithBand) {
  expectFigure(createSeedsFitnessChart({sampleLog(0.0), sampleLog(0.4), sampleLog(-0.2)}, "3 seeds"),
               "fitness_seeds");
}

// Every series of a fitness chart, the band's two edge lines included, goes with the chart
// (an area series does not own its lines; a report draws dozens of such charts).
TEST_F(ChartsTest, AFitnessChartFreesEverySeriesWithIt) {
  for (QChart* chart : {createFitnessChart(sampleLog(0.0), "one run"),
                        createSeedsFitnessChart({sampleLog(0.0), sampleLog(0.4)}, "2 seeds")}) {
    std::vector<QPointer<QObject>> parts;
    for (QAbstractSeries* series : chart->series()) {
      parts.emplace_back(series);
      if (auto* area = qobject_cast<QAreaSeries*>(series)) {
        ASSERT_NE(area->upperSeries(), nullptr);
        ASSERT_NE(area->lowerSeries(), nullptr);
        parts.emplace_back(area->upperSeries());
        parts.emplace_back(area->lowerSeries());
      }
    }
    ASSERT_EQ(parts.size(), 5u);  // the band (its two lines), mean and best
    delete chart;
    for (const QPointer<QObject>& part : parts) EXPECT_TRUE(part.isNull());
  }
}

TEST_F(ChartsTest, InstabilityAgainstDistance) {
  std::vector<WalkPoint> points;
  for (int i = 0; i < 500; ++i)
    points.push_back({std::sin(i * 0.37) * 3.0, 0.5 + std::abs(std::cos(i * 0.11)), i / 50});
  expectFigure(createScatterChart(points, "generation", "G against D", WalkPoint{2.9, 0.6, 9}), "scatter");
  expectFigure(
      createCategoryScatterChart({{1, 0.5, 0}, {2, 0.7, 1}, {-1, 0.9, 2}}, {"01", "02", "03"}, "champions"),
      "scatter_categories", QSize(500, 500));
}

TEST_F(ChartsTest, BoxPlots) {
  expectFigure(createBoxPlotChart({{"01", -0.2, 0.3, 0.5, 0.9, 1.4, {2.5}},
                                   {"02", 0.0, 0.2, 0.4, 0.6, 0.8, {}},
                                   {"03", 0.5, 1.0, 1.2, 1.6, 2.0, {-0.6, 3.1}}},
                                  "fitness F", "F per experiment", "experiment"),
               "boxplot");
}

// The value axis starts at zero when every value is above it (not at a nice number below it),
// and below the lowest value otherwise; the category axis has its title.
TEST_F(ChartsTest, BoxPlotAxesFitTheValues) {
  const auto range = [](QChart* chart) {
    std::unique_ptr<QChart> owned(chart);
    const auto* y = qobject_cast<QValueAxis*>(chart->axes(Qt::Vertical).at(0));
    const auto* x = qobject_cast<QBarCategoryAxis*>(chart->axes(Qt::Horizontal).at(0));
    EXPECT_EQ(x->titleText(), "experiment");
    return std::pair{y->min(), y->max()};
  };
  // Whiskers 0.8 to 12.9 (the champions' F of the paper-small batch, roughly).
  const auto [lo, hi] = range(createBoxPlotChart(
      {{"01", 0.8, 1.6, 1.9, 2.0, 2.8, {}}, {"09", 8.5, 8.6, 9.6, 10.9, 12.9, {}}}, "F", "t", "experiment"));
  EXPECT_EQ(lo, 0.0);
  EXPECT_GE(hi, 12.9);
  EXPECT_LE(hi, 15.0);
  const auto [nlo, nhi] =
      range(createBoxPlotChart({{"01", -0.2, 0.3, 0.5, 0.9, 1.4, {-0.6}}}, "F", "t", "experiment"));
  EXPECT_LT(nlo, -0.6);
  EXPECT_GE(nhi, 1.4);
}

// A batch whose runs have no champion yet: no axes (an empty category axis drew its title,
// "experiment", in the chart's top-left corner), and the title says why the chart is empty.
TEST_F(ChartsTest, ABoxPlotWithoutBoxesHasNoAxes) {
  std::unique_ptr<QChart> chart(createBoxPlotChart({}, "F", "F per experiment", "experiment"));
  EXPECT_TRUE(chart->axes().isEmpty());
  EXPECT_EQ(chart->title(), "F per experiment — no run has a champion yet");
}

TEST_F(ChartsTest, UnwritablePathIsReported) {
  EXPECT_THROW(
      exportChart(createFitnessChart(sampleLog(0), "x"), QSize(100, 100), "/nonexistent/dir/x.png", ""),
      InputError);
}

}  // namespace
}  // namespace leggen::ui

int main(int argc, char** argv) {
  // No display needed: also when CTest lists the tests, before TEST_ENVIRONMENT applies.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
