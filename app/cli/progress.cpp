#include "cli/progress.h"

#include <vector>

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace leggen::cli {

ProgressDisplay::ProgressDisplay(long totalWalks, long walksDone, std::FILE* out)
    : m_out(out),
      m_live(::isatty(::fileno(out)) != 0),
      m_total(totalWalks),
      m_done(walksDone),
      m_start(std::chrono::steady_clock::now()),
      m_lastDraw(m_start) {}

double ProgressDisplay::walksPerSecond() const {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  // Only walks made here count: runs finished or half-done before (a resumed batch) would
  // otherwise show thousands of walks per second.
  return seconds > 0 ? static_cast<double>(m_walked) / seconds : 0.0;
}

std::string ProgressDisplay::eta(long walksDone) const {
  const double rate = walksPerSecond();
  if (rate <= 0 || walksDone >= m_total) return "--";
  const long s = std::lround(static_cast<double>(m_total - walksDone) / rate);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  return text;
}

void ProgressDisplay::walk(int generation, std::size_t done, std::size_t total) {
  ++m_done;
  ++m_walked;
  if (!m_live) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - m_lastDraw < std::chrono::milliseconds(100)) return;
  m_lastDraw = now;
  constexpr int kWidth = 20;
  const int filled = total ? static_cast<int>(kWidth * done / total) : kWidth;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(m_out, "\r\033[K%s%sgen %d [%s] %zu/%zu", m_label.c_str(), m_label.empty() ? "" : " | ",
               generation, bar.c_str(), done, total);
  if (m_haveStats) std::fprintf(m_out, " | best F %.4f mean %.4f", m_best, m_mean);
  std::fprintf(m_out, " | %.1f walks/s | ETA %s", walksPerSecond(), eta(m_done).c_str());
  std::fflush(m_out);
}

void ProgressDisplay::generation(int generation, long evaluations, double best, double mean, double bestD,
                                 double bestG, double bestB) {
  m_best = best;
  m_mean = mean;
  m_haveStats = true;
  m_done = std::max(m_done, evaluations);
  if (m_live) std::fprintf(m_out, "\r\033[K");
  std::fprintf(m_out,
               "generation %3d  walks %6ld  best F %+.4f (D %+.3f m, G %.3f, B %.2f)  mean F %+.4f  "
               "%.1f walks/s  ETA %s\n",
               generation, evaluations, best, bestD, bestG, bestB, mean, walksPerSecond(),
               eta(evaluations).c_str());
  std::fflush(m_out);
}

void ProgressDisplay::note(const std::string& text) {
  if (m_live) std::fprintf(m_out, "\r\033[K");
  std::fprintf(m_out, "%s  (%.1f walks/s, ETA %s)\n", text.c_str(), walksPerSecond(), eta(m_done).c_str());
  std::fflush(m_out);
}

void ProgressDisplay::finish() {
  if (m_live) std::fprintf(m_out, "\r\033[K");
  std::fflush(m_out);
}

// "Checking the champion at the reference steps 0.002, 0.001, 0.0005 s".
std::string referenceCheckNote(const std::vector<double>& steps) {
  std::string text = "Checking the champion at the reference steps";
  char number[32];
  for (std::size_t i = 0; i < steps.size(); ++i) {
    std::snprintf(number, sizeof number, "%s %g", i == 0 ? "" : ",", steps[i]);
    text += number;
  }
  return text + " s";
}

}  // namespace leggen::cli
