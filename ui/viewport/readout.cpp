#include "viewport/readout.h"

namespace leggen::ui {

QStringList readoutLines(const ReplayRecording& recording, std::size_t frame) {
  QStringList lines;
  if (frame >= recording.frames.size()) return lines;
  const SceneFrame& f = recording.frames[frame];
  lines << QStringLiteral("t %1 / %2 s").arg(f.time, 0, 'f', 2).arg(recording.duration(), 0, 'f', 2);
  lines << QStringLiteral("D %1 m   G %2 rad/s   B %3   F %4")
               .arg(f.figures.distance, 0, 'f', 3)
               .arg(f.figures.instability, 0, 'f', 4)
               .arg(f.figures.contacts, 0, 'f', 3)
               .arg(f.figures.fitness, 0, 'f', 4);
  if (frame + 1 == recording.frames.size()) {
    if (recording.result.outcome != WalkOutcome::Completed)
      lines << QStringLiteral("%1: %2").arg(QString::fromStdString(toString(recording.result.outcome)),
                                            QString::fromStdString(recording.result.reason));
    if (recording.hasRecorded)
      lines << (recording.matchesRecorded ? QStringLiteral("= the recorded figures, exactly")
                                          : QStringLiteral("≠ the recorded figures differ"));
  }
  return lines;
}

QString readoutText(const QStringList& lines) {
  const QString figures = lines.mid(0, 2).join("   ");
  return lines.size() > 2 ? figures + "\n" + lines.mid(2).join("   ") : figures;
}

}  // namespace leggen::ui
