// Figures drawn offscreen into a folder, as PNG and SVG (leggen-render's report and robustness
// figures).
#pragma once

#include <string>
#include <vector>

class QChart;

namespace leggen::render {

/// Starts the Qt application for Qt Charts on the offscreen platform (no display needed).
void startChartApplication();

class FigureWriter {
 public:
  explicit FigureWriter(const std::string& dir);
  /// Writes `chart` as NAME.png and NAME.svg, and deletes it.
  void write(QChart* chart, const std::string& name);
  const std::vector<std::string>& written() const { return m_written; }

 private:
  std::string m_dir;
  std::vector<std::string> m_written;
};

}  // namespace leggen::render
