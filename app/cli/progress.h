// Progress of long work on the terminal: a live bar on a terminal (generation, walks, best and
// mean F, walks per second, ETA), one plain line per generation otherwise (logs, pipes).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace leggen::cli {

class ProgressDisplay {
 public:
  /// `totalWalks`: the evaluation budget (for the ETA); `out`: where to draw (stderr).
  ProgressDisplay(long totalWalks, long walksDone, std::FILE* out = stderr);

  /// A walk of `generation` finished (`done` of `total` in this generation).
  void walk(int generation, std::size_t done, std::size_t total);
  /// A generation finished.
  void generation(int generation, long evaluations, double best, double mean, double bestD, double bestG,
                  double bestB);
  /// Ends the live line.
  void finish();
  /// A prefix for the live line (e.g. the run of a batch).
  void setLabel(std::string label) { m_label = std::move(label); }
  /// Sets the walks done so far (for the ETA of a batch).
  void setDone(long walksDone) { m_done = walksDone; }
  /// Prints a line of its own above the live line.
  void note(const std::string& text);

  /// Walks made since the display started (walk() calls), per second of wall time.
  double walksPerSecond() const;

 private:
  std::string eta(long walksDone) const;

  std::FILE* m_out;
  bool m_live;
  long m_total, m_done;
  long m_walked = 0;  // walks made since this display started
  double m_best = 0.0, m_mean = 0.0;
  bool m_haveStats = false;
  std::string m_label;
  std::chrono::steady_clock::time_point m_start, m_lastDraw;
};

/// "Checking the champion at the reference steps 0.002, 0.001, 0.0005 s".
std::string referenceCheckNote(const std::vector<double>& timeSteps);

}  // namespace leggen::cli
