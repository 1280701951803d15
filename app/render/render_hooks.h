// leggen-render's Qt work, set as leggen-cli's hooks (cli/qt_part.h) by its main.
#pragma once

#include <string>
#include <vector>

#include "cli/qt_part.h"

namespace leggen::render {

/// The batch report's figures in `dir` (PNG and SVG, drawn offscreen); returns their names.
std::vector<std::string> drawReportFigures(const BatchReport& report, const std::string& dir);

/// The figures of the robustness folder `dir` (its walks.csv) in `figuresDir`; returns their names.
std::vector<std::string> drawRobustnessFigures(const std::string& dir, const std::string& figuresDir);

std::string checkVideo(const cli::VideoRequest& request, double duration);
/// Finds a display for OpenGL: without one, runs `leggen-render replay replayArgs…` again under
/// a private virtual X server (xvfb-run), and does not return. Then starts the Qt application.
/// @throws std::runtime_error when no display can be had.
void prepareVideo(const cli::Args& replayArgs);
cli::VideoOutcome renderVideo(const ReplayRecording& recording, const std::string& label,
                              const cli::VideoRequest& request);

/// Starts this process's Qt application once (QApplication for widgets, else QGuiApplication);
/// endApplication() ends it before main returns (Qt must not outlive main's statics' order).
void startApplication(bool widgets);
void endApplication();

}  // namespace leggen::render
