// The world a walk happens in, as written in a world file (`leggen.world/1`, docs/world-file.md):
// a base ground (flat, a slope or rough ground) and a list of features on it (steps, obstacles,
// friction patches). Plain data with default member values; readWorldSpec / parseWorld check it
// strictly (every problem with the file and the field path), checkWorld checks one made in code.
// A world may also carry a perturbation set: the ranges its walks' worlds are drawn from.
//
// Axes as in the robot file: x forward (the walking direction), y up, z lateral. Lengths in
// metres, angles in degrees in the file (fields *_deg).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "leggen/sim/perturbation.h"

namespace leggen {

inline constexpr const char* kWorldSchema = "leggen.world/1";

enum class GroundKind {
  Flat,   ///< the plane y = 0 (today's ground)
  Slope,  ///< a plane through the origin rising along +x by angle_deg (negative: falling)
  Rough,  ///< a seeded heightfield between y = 0 and y = amplitude over a region, y = 0 beyond
};

struct GroundSpec {
  GroundKind kind = GroundKind::Flat;
  double angleDeg = 0.0;  ///< slope: the rise along +x, degrees (negative goes down)
  // rough ground
  double amplitude = 0.01;              ///< m: heights from 0 to amplitude
  double wavelength = 0.2;              ///< m: the distance between independent heights
  int seed = 1;                         ///< the heights' random stream
  std::array<double, 2> x{-2.0, 30.0};  ///< m: the rough region along x, [from, to]
  std::array<double, 2> z{-3.0, 3.0};   ///< m: the rough region along z
};

enum class FeatureKind {
  Steps,          ///< a staircase going up along +x
  Obstacles,      ///< boxes standing on the ground, scattered (seeded) or listed
  FrictionPatch,  ///< a region of the ground with its own friction coefficient
};

/// One box of an obstacle list.
struct ObstacleBox {
  std::array<double, 2> at{1.0, 0.0};          ///< m: centre, x and z
  std::array<double, 3> size{0.1, 0.02, 0.1};  ///< m: x, y (height above the ground), z
  double yawDeg = 0.0;                         ///< turn about the vertical, degrees
};

struct FeatureSpec {
  FeatureKind kind = FeatureKind::Steps;
  // steps
  double height = 0.02;  ///< m, each step's rise
  double depth = 0.3;    ///< m, each step's run along x
  double startX = 0.5;   ///< m, where the first step begins
  int count = 10;        ///< steps (the last one goes on as a level top to x = kStepsEndX)
  double width = 10.0;   ///< m, along z, centred on z = 0
  // obstacles: `count` boxes of `size` scattered over the region x × z with `seed`, or `boxes`
  std::array<double, 3> size{0.1, 0.02, 0.1};
  int seed = 1;
  std::array<double, 2> x{0.5, 10.0};
  std::array<double, 2> z{-1.0, 1.0};
  std::vector<ObstacleBox> boxes;
  // friction patch: the region x × z (as above) and its friction coefficient
  double friction = 0.3;
};

/// The last step of a staircase reaches to this x, m.
inline constexpr double kStepsEndX = 100.0;

struct WorldSpec {
  std::string name = "flat";
  GroundSpec ground;
  std::vector<FeatureSpec> features;
  /// How far a walk's world may differ from this one (leggen/sim/perturbation.h); by default
  /// nothing varies.
  PerturbationSpec perturbations;
};

/// Whether `world` is today's flat ground with nothing on it: walks on it take the flat path,
/// bit-identical to walks without a world.
bool isFlat(const WorldSpec& world);
/// Whether `world` is flat and varies nothing: files and messages leave such a world out, so
/// they read as they did before worlds existed.
bool isDefaultWorld(const WorldSpec& world);

/// @throws InputError with every problem, each naming `source` and the field path.
void checkWorld(const WorldSpec& world, const std::string& source);
/// Reads and checks a world file. @throws InputError.
WorldSpec readWorldSpec(const std::string& path);
/// The same from JSON text; `source` names it in messages. @throws InputError.
WorldSpec parseWorld(const std::string& text, const std::string& source);
/// The world file's text (schema first).
std::string worldToJsonText(const WorldSpec& world);
/// Writes a world file atomically (a temporary file, then a rename).
void saveWorld(const WorldSpec& world, const std::string& path);

std::string toString(GroundKind kind);
std::string toString(FeatureKind kind);

}  // namespace leggen
