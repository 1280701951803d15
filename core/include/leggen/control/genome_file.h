// Genome files (docs/genome-file.md): a gait's genes by name, with the method and pattern that
// read them. Example:
//   {"schema": "leggen.genome/1", "robot": "TetraL3J", "method": "angles", "pattern": "trot",
//    "genes": {"s0.FL.hip": 0.12, "s0.FL.knee": -0.5, ..., "s1.k": 0.8}}
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "leggen/common/rng.h"
#include "leggen/control/gait.h"

namespace leggen {

struct GenomeFile {
  std::string robot;  ///< name of the robot it was evolved for (informational)
  GaitMethod method = GaitMethod::Angles;
  GaitPattern pattern = GaitPattern::Trot;
  std::vector<std::pair<std::string, double>> genes;  ///< in file order
};

/// Reads a genome file. @throws InputError naming the file and the field.
GenomeFile readGenomeFile(const std::string& path);
/// The same from JSON text; `source` names it in messages.
GenomeFile parseGenomeFile(const std::string& text, const std::string& source);

/// The genes in `layout` order. Every gene of the layout must be present, none other, each
/// within its bounds. @throws InputError listing every problem, prefixed with `source`.
std::vector<double> genesInLayout(const GenomeFile& file, const GenomeLayout& layout,
                                  const std::string& source);

/// Genome-file JSON text for `genes` laid out as `layout`.
std::string genomeToJsonText(const std::string& robot, GaitMethod method, GaitPattern pattern,
                             const GenomeLayout& layout, const std::vector<double>& genes);

/// Every gene uniform within its bounds.
std::vector<double> randomGenome(const GenomeLayout& layout, Rng& rng);

}  // namespace leggen
