// The replay's readout: time, and D, G, B, F of the walk so far; at the end, whether the figures
// equal the recorded ones. Shown in the control bar and drawn into video frames.
#pragma once

#include <QString>
#include <QStringList>

#include "leggen/replay/replay_recording.h"

namespace leggen::ui {

/// "t 12.30 / 60.00 s", "D 4.512 m   G 0.5321 rad/s   B 2.005   F 2.9913" and, on the last frame
/// of a recording with recorded figures, "= the recorded figures, exactly" (or a mismatch line).
QStringList readoutLines(const ReplayRecording& recording, std::size_t frame);
/// The readout's lines as the replay bar shows them: the time and the figures on its first line,
/// how the walk ended (at the last frame) on the second.
QString readoutText(const QStringList& lines);

}  // namespace leggen::ui
