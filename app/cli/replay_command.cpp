#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/qt_part.h"
#include "cli/robot_argument.h"
#include "cli/setup.h"
#include "leggen/common/error.h"
#include "leggen/control/genome_file.h"
#include "leggen/io/trajectory.h"
#include "leggen/replay/gait_export.h"
#include "leggen/replay/replay_recording.h"
#include "leggen/run/champion_file.h"

namespace leggen::cli {

int replayCommand(const Args& rawArgs) {
  ArgParser parser("replay",
                   "FILE.json [--csv OUT] [--joint-trajectory OUT] [--rate HZ] [--save-genome OUT] [--video "
                   "OUT [--size WxH] [--fps N]] [--json]",
                   "Re-walks a champion (champion.json of a run) or a genome file and prints its\n"
                   "figures. For a champion, the figures must equal the recorded ones exactly\n"
                   "(exit status 1 if they do not). --csv writes the joint angles, feet and\n"
                   "contacts over time; --joint-trajectory the joint schedule for a real robot's\n"
                   "servos or a ROS JointTrajectory (JSON, joints named as in leggen-cli export). --video "
                   "renders the walk (OUT.mp4 or OUT.webm with ffmpeg,\n"
                   "else PNG frames; a folder: PNG frames); without a display it runs under xvfb-run.");
  parser.positional("FILE", "champion.json, or a genome file (then --robot is needed).");
  parser.option("robot", "ROBOT",
                "For a genome file: the robot to walk (a file, or a name: tetra_l3j, ...).");
  parser.option("params", "FILE", "For a genome file: parameters (default: built-in).");
  parser.option("world", "FILE", "For a genome file: the world to walk in (default: the flat ground).");
  parser.option("csv", "OUT", "Write the trajectory as CSV.");
  parser.option("save-genome", "OUT", "Write the walked genome as a genome file (leggen.genome/1).");
  parser.option(
      "joint-trajectory", "OUT",
      "Write the joint schedule as JSON (leggen.joint_trajectory/1: joint names, radians, seconds).");
  parser.option("rate", "HZ",
                "Rows (points) per second of the CSV and JSON (default: every control period).");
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
  recorded = isChampionFile(file);
  if (recorded) {
    if (args.has("world"))
      throw InputError("--world: " + file + " is a champion file: it walks on the world it records");
    champion = readChampionFile(file);
  } else {
    if (!args.has("robot")) throw InputError(file + ": a genome file: give the robot with --robot FILE");
    const std::string robotFile = robotArgument(args.value("robot"));
    const RobotModel robot = loadRobot(robotFile);
    champion.setup = {robot.spec(),
                      robotFile,
                      args.has("params") ? loadParams(args.value("params")) : defaultParams(),
                      GaitMethod::Angles,
                      GaitPattern::Trot,
                      loadWorldFromFlag(args)};
    const GenomeFile genome = readGenomeFile(file);
    champion.setup.method = genome.method;
    champion.setup.pattern = genome.pattern;
    champion.genes = genesInLayout(
        genome, genomeLayout(genome.method, genome.pattern, robot, champion.setup.params), file);
  }
  const WalkSetup& setup = champion.setup;
  const RobotModel model = buildRobotModel(setup.robot, setup.robotSource);
  const double rate = args.number("rate", 0.0);
  if (args.has("rate") && !(rate > 0.0))
    throw InputError("--rate: must be > 0 Hz, got " + args.value("rate"));

  // A video: drawn by leggen-render (it runs this command itself). Its settings are checked
  // before anything is walked or rendered, then a display is found.
  const bool video = args.has("video");
  VideoRequest videoRequest;
  if (video) {
    if (!qtPart().renderVideo) execRenderProgram("replay", rawArgs, "--video");
    videoRequest.output = args.value("video");
    videoRequest.size = args.value("size", "1280x720");
    videoRequest.fps = args.number("fps", 30.0);
    videoRequest.start = args.number("start", 0.0);
    videoRequest.end = args.number("end", -1.0);
    videoRequest.cameraHeight = 0.6 * model.standingHeight();
    videoRequest.cameraDistance = std::max(0.8, setup.robot.body.size[0] + 1.0);
    videoRequest.world = setup.world;
    if (const std::string p = qtPart().checkVideo(videoRequest, setup.params.walk.time); !p.empty())
      throw InputError(p);
    qtPart().prepareVideo(rawArgs);
  }

  ReplayRequest request;
  request.setup = setup;
  request.genes = champion.genes;
  if (recorded) request.recorded = champion.figures;
  const GaitExport walked = exportGait(request, {args.value("save-genome", ""), args.value("csv", ""), rate,
                                                 args.value("joint-trajectory", "")});
  const ReplayRecording& replay = walked.replay;
  const WalkResult& r = replay.result;
  VideoOutcome videoResult;
  if (video)
    videoResult = qtPart().renderVideo(replay, recorded ? "champion of " + file : file, videoRequest);

  const WalkResult& want = champion.figures;
  const bool same = replay.matchesRecorded;
  if (args.has("json")) {
    nlohmann::ordered_json out = walkFiguresJson(r);
    if (recorded) out["matches_recorded"] = same;
    if (replay.score) out["score_over_drawn_worlds"] = walkFiguresJson(*replay.score);
    if (video) {
      out["video"] = videoResult.written;
      out["video_frames"] = videoResult.frames;
      out["video_encoded"] = videoResult.encoded;
    }
    std::cout << out.dump() << "\n";
  } else {
    std::printf("%s: %s on %s, %s %s\n", file.c_str(), recorded ? "champion" : "genome", model.name().c_str(),
                toString(setup.method).c_str(), toString(setup.pattern).c_str());
    std::printf("outcome   %s after %.2f s%s%s\n", toString(r.outcome).c_str(), r.simulatedTime,
                r.reason.empty() ? "" : ": ", r.reason.c_str());
    std::printf("F %+.6f  D %+.4f m  G %.4f rad/s  B %.3f\n", r.fitness, r.distance, r.instability,
                r.contacts);
    if (const auto& s = replay.score)
      std::printf(
          "(the walk on the nominal world of \"%s\"; the genome's score over its %d drawn worlds:)\n"
          "F %+.6f  D %+.4f m  G %.4f rad/s  B %.3f  (%s)\n",
          setup.world.name.c_str(), walksPerGenome(setup), s->fitness, s->distance, s->instability,
          s->contacts, toString(s->outcome).c_str());
    if (recorded)
      std::printf("%s\n", same ? "The figures equal the recorded ones exactly."
                               : "MISMATCH: the recorded figures were different:");
    if (recorded && !same)
      std::printf("F %+.17g  D %+.17g  G %.17g  B %.17g\n", want.fitness, want.distance, want.instability,
                  want.contacts);
    if (args.has("csv"))
      std::printf("trajectory: %s (%zu rows)\n", args.value("csv").c_str(), walked.trajectoryRows);
    if (args.has("joint-trajectory"))
      std::printf("joint trajectory: %s (%zu points)\n", args.value("joint-trajectory").c_str(),
                  walked.trajectoryRows);
    if (args.has("save-genome")) std::printf("genome: %s\n", args.value("save-genome").c_str());
    if (video)
      std::printf("video: %s (%d frames, %dx%d at %g frames/s%s%s)\n", videoResult.written.c_str(),
                  videoResult.frames, videoResult.width, videoResult.height, videoRequest.fps,
                  videoResult.note.empty() ? "" : "; ", videoResult.note.c_str());
  }
  return recorded && !same ? 1 : 0;
}

}  // namespace leggen::cli
