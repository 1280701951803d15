// --robot takes a robot file, or the name of a robot that comes with the program ("tetra_l3j"):
// looked for in the installed data (../share/leggen/robots next to the program) and in robots/ of
// the source tree the program was built in.
#pragma once

#include <string>

namespace leggen::cli {

/// The file `given` names: itself when it is a path (has a '/', ends in .json, or exists), else the
/// robot of that name that comes with the program. @throws InputError naming the robots there are.
std::string robotArgument(const std::string& given);

/// The same for any data that comes with the program: `folder` (e.g. "resources/worlds") of the
/// installed data (../share/leggen/<folder>) or of the source tree (found by `probe`, a file in
/// it); `flag` and `what` name it in the message ("--world", "world").
std::string dataFileArgument(const std::string& given, const std::string& folder, const std::string& probe,
                             const std::string& flag, const std::string& what);

}  // namespace leggen::cli
