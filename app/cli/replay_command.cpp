#include <QGuiApplication>
#include <QStandardPaths>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/setup.h"
#include "leggen/champion_file.h"
#include "leggen/error.h"
#include "leggen/genome_file.h"
#include "leggen/trajectory.h"
#include "viewport/replay_recording.h"
#include "viewport/video_export.h"

namespace leggen::cli {
namespace {

// OpenGL needs a display. Without one, the command runs itself again under a private virtual X
// server (xvfb-run -a picks a free display number), which exits with the command's status.
// Returns only if that is not needed or not possible (then `problem` says why).
void runUnderXvfbIfHeadless(const Args& rawArgs, std::string* problem) {
  const bool display = !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
  const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
  if (display || (!platform.isEmpty() && platform != "xcb")) return;
  if (qEnvironmentVariableIsSet("LEGGEN_UNDER_XVFB")) {
    *problem = "--video: the virtual X server started no display";
    return;
  }
  const QString xvfbRun = QStandardPaths::findExecutable("xvfb-run");
  if (xvfbRun.isEmpty()) {
    *problem = "--video needs OpenGL, and there is no display (DISPLAY is not set) and no xvfb-run to "
               "start a virtual one (apt-get install xvfb xauth)";
    return;
  }
  std::error_code ec;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  if (ec) {
    *problem = "--video: cannot find this program's path to run it under xvfb-run: " + ec.message();
    return;
  }
  std::vector<std::string> argv{xvfbRun.toStdString(), "-a", "-s", "-screen 0 640x480x24", self, "replay"};
  argv.insert(argv.end(), rawArgs.begin(), rawArgs.end());
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  std::fflush(stdout);
  setenv("LEGGEN_UNDER_XVFB", "1", 1);
  execv(cargv[0], cargv.data());
  *problem = "--video: cannot run " + argv[0];
}

}  // namespace

int replayCommand(const Args& rawArgs) {
  ArgParser parser("replay", "FILE.json [--csv OUT [--rate HZ]] [--video OUT [--size WxH] [--fps N]] [--json]",
                   "Re-walks a champion (champion.json of a run) or a genome file and prints its\n"
                   "figures. For a champion, the figures must equal the recorded ones exactly\n"
                   "(exit status 1 if they do not). --csv writes the joint angles, feet and\n"
                   "contacts over time. --video renders the walk (OUT.mp4 or OUT.webm with ffmpeg,\n"
                   "else PNG frames; a folder: PNG frames); without a display it runs under xvfb-run.");
  parser.positional("FILE", "champion.json, or a genome file (then --robot is needed).");
  parser.option("robot", "FILE", "For a genome file: the robot to walk.");
  parser.option("params", "FILE", "For a genome file: parameters (default: built-in).");
  parser.option("csv", "OUT", "Write the trajectory as CSV.");
  parser.option("rate", "HZ", "Rows per second of the CSV (default: every control period).");
  parser.option("video", "OUT", "Render a video: OUT.mp4, OUT.webm, or a new folder for PNG frames.");
  parser.option("size", "WxH", "Video frame size in pixels, even (default 1280x720).");
  parser.option("fps", "N", "Video frames per second of walk time (default 30).");
  parser.option("start", "S", "Video from walk time S seconds (default 0).");
  parser.option("end", "S", "Video up to walk time S seconds (default: the walk's end).");
  parser.flag("json", "Print one JSON object.");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  const std::string file = args.positional().at(0);

  // A champion carries its robot and parameters; a genome file needs them from the flags.
  ChampionFile champion;
  bool recorded = false;
  {
    std::ifstream in(file);
    const auto j = nlohmann::ordered_json::parse(in, nullptr, false);
    recorded = j.is_object() && j.value("schema", std::string()) == "leggen.champion/1";
  }
  if (recorded) {
    champion = readChampionFile(file);
  } else {
    if (!args.has("robot")) throw InputError(file + ": a genome file: give the robot with --robot FILE");
    const RobotModel robot = loadRobot(args.value("robot"));
    champion.setup = {robot.spec(), args.value("robot"),
                      args.has("params") ? loadParams(args.value("params")) : defaultParams()};
    const GenomeFile genome = readGenomeFile(file);
    champion.setup.method = genome.method;
    champion.setup.pattern = genome.pattern;
    champion.genes = genesInLayout(
        genome, genomeLayout(genome.method, genome.pattern, robot, champion.setup.params), file);
  }
  const WalkSetup& setup = champion.setup;
  const RobotModel model = buildRobotModel(setup.robot, setup.robotSource);
  const double rate = args.number("rate", 0.0);
  if (args.has("rate") && !(rate > 0.0)) throw InputError("--rate: must be > 0 Hz, got " + args.value("rate"));
  TrajectoryRecorder trajectory(model, rate);

  // A video: check its settings before walking or rendering anything, then find a display.
  const bool video = args.has("video");
  ui::VideoSettings videoSettings;
  std::unique_ptr<QGuiApplication> app;
  if (video) {
    videoSettings.output = QString::fromStdString(args.value("video"));
    if (const QString p = ui::parseVideoSize(QString::fromStdString(args.value("size", "1280x720")), &videoSettings.size);
        !p.isEmpty())
      throw InputError(p.toStdString());
    videoSettings.fps = args.number("fps", 30.0);
    videoSettings.start = args.number("start", 0.0);
    videoSettings.end = args.number("end", -1.0);
    if (const QString p = ui::checkVideoSettings(videoSettings, setup.params.walk.time); !p.isEmpty())
      throw InputError(p.toStdString());
    std::string problem;
    runUnderXvfbIfHeadless(rawArgs, &problem);
    if (!problem.empty()) throw std::runtime_error(problem);
    static int argc = 1;
    static char name[] = "leggen-cli";
    static char* argv[] = {name, nullptr};
    app = std::make_unique<QGuiApplication>(argc, argv);
    videoSettings.camera.setPreset(ui::OrbitCamera::Preset::ThreeQuarter,
                                   QVector3D(0.0f, static_cast<float>(0.6 * model.standingHeight()), 0.0f),
                                   static_cast<float>(std::max(0.8, setup.robot.body.size[0] + 1.0)));
  }

  ui::ReplayRequest request;
  request.setup = setup;
  request.genes = champion.genes;
  if (recorded) request.recorded = champion.figures;
  std::function<void(const WalkSample&)> onSample;
  if (args.has("csv")) onSample = [&](const WalkSample& s) { trajectory.record(s); };
  const ui::ReplayRecording replay = ui::recordReplay(request, onSample);
  const WalkResult& r = replay.result;
  if (args.has("csv")) trajectory.save(args.value("csv"));
  ui::VideoResult videoResult;
  if (video) {
    const std::string label = recorded ? "champion of " + file : file;
    videoResult = ui::exportVideo(replay, QString::fromStdString(label), videoSettings);
  }

  const WalkResult& want = champion.figures;
  const bool same = r.distance == want.distance && r.instability == want.instability &&
                    r.contacts == want.contacts && r.fitness == want.fitness &&
                    r.outcome == want.outcome;
  if (args.has("json")) {
    nlohmann::ordered_json out = walkFiguresJson(r);
    if (recorded) out["matches_recorded"] = same;
    if (video) {
      out["video"] = videoResult.written.toStdString();
      out["video_frames"] = videoResult.frames;
      out["video_encoded"] = videoResult.encoded;
    }
    std::cout << out.dump() << "\n";
  } else {
    std::printf("%s: %s on %s, %s %s\n", file.c_str(), recorded ? "champion" : "genome",
                model.name().c_str(), toString(setup.method).c_str(), toString(setup.pattern).c_str());
    std::printf("outcome   %s after %.2f s%s%s\n", toString(r.outcome).c_str(), r.simulatedTime,
                r.reason.empty() ? "" : ": ", r.reason.c_str());
    std::printf("F %+.6f  D %+.4f m  G %.4f rad/s  B %.3f\n", r.fitness, r.distance, r.instability,
                r.contacts);
    if (recorded)
      std::printf("%s\n", same ? "The figures equal the recorded ones exactly."
                               : "MISMATCH: the recorded figures were different:");
    if (recorded && !same)
      std::printf("F %+.17g  D %+.17g  G %.17g  B %.17g\n", want.fitness, want.distance,
                  want.instability, want.contacts);
    if (args.has("csv")) std::printf("trajectory: %s (%zu rows)\n", args.value("csv").c_str(), trajectory.rows());
    if (video)
      std::printf("video: %s (%d frames, %dx%d at %g frames/s%s%s)\n", videoResult.written.toStdString().c_str(),
                  videoResult.frames, videoSettings.size.width(), videoSettings.size.height(), videoSettings.fps,
                  videoResult.note.isEmpty() ? "" : "; ", videoResult.note.toStdString().c_str());
  }
  return recorded && !same ? 1 : 0;
}

}  // namespace leggen::cli
