#include "leggen/sim/world_spec.h"

#include <cmath>

#include "io/json_archive.h"
#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"
#include "sim/world_visit.h"

namespace leggen {
namespace {

// The heightfield's samples (four per wavelength) at most: 4 million doubles, 32 MB.
constexpr double kMaxHeightfieldSamples = 4e6;

void checkRange(const std::array<double, 2>& r, const std::string& field, const std::string& source,
                std::vector<InputProblem>& problems) {
  if (!(r[0] < r[1]))
    problems.push_back({source, field,
                        "must be [from, to] with from < to, got [" + io::formatNumber(r[0]) + ", " +
                            io::formatNumber(r[1]) + "]"});
}

// Checks across fields, once every field is within its range.
std::vector<InputProblem> checkAcross(const WorldSpec& w, const std::string& source) {
  std::vector<InputProblem> problems;
  if (w.name.empty()) problems.push_back({source, "name", "must not be empty"});
  const GroundSpec& g = w.ground;
  if (g.kind == GroundKind::Rough) {
    checkRange(g.x, "ground.x", source, problems);
    checkRange(g.z, "ground.z", source, problems);
    const double spacing = g.wavelength / 4.0;
    const double samples =
        (std::floor((g.x[1] - g.x[0]) / spacing) + 1) * (std::floor((g.z[1] - g.z[0]) / spacing) + 1);
    if (problems.empty() && samples > kMaxHeightfieldSamples)
      problems.push_back({source, "ground",
                          "the rough region holds " + io::formatNumber(samples) +
                              " heights (four per wavelength), more than " +
                              io::formatNumber(kMaxHeightfieldSamples) +
                              ": make x or z narrower or the wavelength longer"});
  }
  for (std::size_t i = 0; i < w.features.size(); ++i) {
    const FeatureSpec& f = w.features[i];
    const std::string at = "features[" + std::to_string(i) + "]";
    if (f.kind == FeatureKind::FrictionPatch || (f.kind == FeatureKind::Obstacles && f.boxes.empty())) {
      checkRange(f.x, at + ".x", source, problems);
      checkRange(f.z, at + ".z", source, problems);
    }
  }
  const PerturbationSpec& p = w.perturbations;
  for (const auto& [range, field] : {std::pair{&p.frictionScale, "friction_scale"},
                                     {&p.bodyMassScale, "body_mass_scale"},
                                     {&p.legMassScale, "leg_mass_scale"},
                                     {&p.motorTorqueScale, "motor_torque_scale"},
                                     {&p.motorSpeedScale, "motor_speed_scale"},
                                     {&p.pushes.timeS, "pushes.time_s"},
                                     {&p.pushes.impulseNs, "pushes.impulse_Ns"},
                                     {&p.pushes.directionDeg, "pushes.direction_deg"}})
    if (!((*range)[0] <= (*range)[1]))
      problems.push_back({source, std::string("perturbations.") + field,
                          "must be [from, to] with from <= to, got [" + io::formatNumber((*range)[0]) + ", " +
                              io::formatNumber((*range)[1]) + "]"});
  return problems;
}

WorldSpec worldFromJson(const io::Json& json, const std::string& source) {
  std::vector<InputProblem> problems;
  WorldSpec world;
  io::JsonReader reader(json, source, "", problems);
  std::string schema;
  reader.field("schema", schema, io::Need::Required);
  if (!schema.empty() && schema != kWorldSchema)
    reader.problem("schema", std::string("must be \"") + kWorldSchema + "\", got \"" + schema + "\"");
  visit(reader, world);
  reader.finish();
  if (problems.empty()) problems = checkAcross(world, source);
  if (!problems.empty()) throw InputError(std::move(problems));
  return world;
}

}  // namespace

bool isFlat(const WorldSpec& world) {
  return world.ground.kind == GroundKind::Flat && world.features.empty();
}

bool isDefaultWorld(const WorldSpec& world) { return isFlat(world) && !variesAnything(world.perturbations); }

void checkWorld(const WorldSpec& world, const std::string& source) {
  std::vector<InputProblem> problems = io::fieldProblems(world, source);
  if (problems.empty()) problems = checkAcross(world, source);
  if (!problems.empty()) throw InputError(std::move(problems));
}

WorldSpec readWorldSpec(const std::string& path) { return worldFromJson(io::readJsonFile(path), path); }

WorldSpec parseWorld(const std::string& text, const std::string& source) {
  return worldFromJson(io::parseJson(text, source), source);
}

std::string worldToJsonText(const WorldSpec& world) { return io::toJsonText(kWorldSchema, world); }

void saveWorld(const WorldSpec& world, const std::string& path) {
  writeFileAtomically(path, worldToJsonText(world));
}

std::string toString(GroundKind kind) {
  switch (kind) {
    case GroundKind::Flat: return "flat";
    case GroundKind::Slope: return "slope";
    case GroundKind::Rough: return "rough";
  }
  return "?";
}

std::string toString(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::Steps: return "steps";
    case FeatureKind::Obstacles: return "obstacles";
    case FeatureKind::FrictionPatch: return "friction_patch";
  }
  return "?";
}

}  // namespace leggen
