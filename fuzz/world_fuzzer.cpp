// The world file (docs/world-file.md): readWorldSpec on the input as a file and parseWorld on the
// same text. Only InputError may escape. A world that loads must agree with parseWorld, save
// (worldToJsonText) as text that loads back as itself, and make a terrain whose surface is finite
// where the robot starts; a draw of its perturbation set keeps within the set's ranges.
#include <cmath>
#include <cstdint>
#include <optional>

#include "fuzz_support.h"
#include "leggen/sim/perturbation.h"
#include "leggen/sim/terrain.h"
#include "leggen/sim/world_spec.h"

using namespace leggen;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::textOf(data, size);
  const std::string path = fuzz::scratchDir() + "/world.json";
  fuzz::writeFile(path, text);

  std::optional<WorldSpec> spec;
  fuzz::allowOnly("readWorldSpec", [&] { spec = readWorldSpec(path); });
  std::optional<WorldSpec> parsed;
  fuzz::allowOnly("parseWorld", [&] { parsed = parseWorld(text, path); });
  if (spec.has_value() != parsed.has_value())
    fuzz::fail("loading the file and parseWorld on its text disagree on whether it is a world");
  if (!spec) return 0;

  const std::string saved = worldToJsonText(*spec);
  if (worldToJsonText(*parsed) != saved) fuzz::fail("the file and parseWorld read different worlds");
  std::optional<WorldSpec> back;
  if (!fuzz::allowOnly("parseWorld (of the saved world)", [&] { back = parseWorld(saved, "saved"); }))
    fuzz::fail("a world that loads saves as a file that does not:\n" + saved);
  if (worldToJsonText(*back) != saved) fuzz::fail("a saved world reads back as another:\n" + saved);
  // A draw of its perturbation set keeps within the set's ranges.
  const PerturbationSpec& p = spec->perturbations;
  const PerturbationDraw d = drawPerturbation(p, size);
  if (varies(p, PerturbationKind::Friction) &&
      !(d.frictionScale >= p.frictionScale[0] && d.frictionScale <= p.frictionScale[1]))
    fuzz::fail("a drawn friction scale is outside its range:\n" + saved);
  if (d.controlDelay < 0 || d.controlDelay > p.controlDelayPeriods)
    fuzz::fail("a drawn control delay is outside its range:\n" + saved);
  if (d.pushes.size() != (varies(p, PerturbationKind::Push) ? static_cast<std::size_t>(p.pushes.count) : 0u))
    fuzz::fail("a draw has another number of pushes than the set asks:\n" + saved);
  // The terrain of a small world (a large rough region takes long to make: the loader's limit,
  // 4 million heights, is for people; the fuzzer keeps to 100 000).
  const GroundSpec& g = spec->ground;
  const double samples = g.kind == GroundKind::Rough ? ((g.x[1] - g.x[0]) / (g.wavelength / 4) + 1) *
                                                           ((g.z[1] - g.z[0]) / (g.wavelength / 4) + 1)
                                                     : 0.0;
  std::size_t boxes = 0;
  for (const FeatureSpec& f : spec->features)
    boxes += f.kind == FeatureKind::Steps ? static_cast<std::size_t>(f.count)
             : f.kind == FeatureKind::Obstacles
                 ? (f.boxes.empty() ? static_cast<std::size_t>(f.count) : f.boxes.size())
                 : 0;
  if (samples > 1e5 || boxes > 2000) return 0;
  const Terrain terrain(*spec);
  const double h = terrain.highestOver(-0.5, 0.5, -0.5, 0.5);
  if (!std::isfinite(h)) fuzz::fail("the terrain's surface at the start is not finite:\n" + saved);
  return 0;
}
