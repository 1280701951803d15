#include <algorithm>
#include <filesystem>

#include "charts/robustness_chart.h"
#include "render/figure_writer.h"
#include "render/render_hooks.h"

namespace leggen::render {

std::vector<std::string> drawRobustnessFigures(const std::string& dir, const std::string& figuresDir) {
  std::vector<RobustnessSubject> subjects;
  std::vector<RobustnessWalk> walks;
  readRobustnessWalks((std::filesystem::path(dir) / "walks.csv").string(), subjects, walks);
  startChartApplication();
  FigureWriter figures(figuresDir);
  // F per group of worlds, one figure per label (its champions pooled).
  for (const std::string& label : ui::robustnessLabels(subjects))
    figures.write(ui::createRobustnessBoxChart(subjects, walks, label,
                                               QString::fromStdString("F on drawn worlds: " + label)),
                  "fitness_by_perturbation_" + ui::figureNamePart(label));
  // F against the size of each kind drawn (the terrain's seed has no size to speak of).
  for (int k = 0; k < kPerturbationKinds; ++k) {
    const auto kind = static_cast<PerturbationKind>(k);
    if (kind == PerturbationKind::Terrain) continue;
    const bool drawn = std::any_of(walks.begin(), walks.end(),
                                   [&](const RobustnessWalk& w) { return w.group == toString(kind); });
    if (!drawn) continue;
    figures.write(ui::createPerturbationSizeChart(subjects, walks, kind,
                                                  QString::fromStdString("F against the " + sizeLabel(kind))),
                  "fitness_against_" + toString(kind));
  }
  return figures.written();
}

}  // namespace leggen::render
