#include "cli/robot_argument.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "leggen/common/error.h"

namespace leggen::cli {
namespace {

namespace fs = std::filesystem;

// Where the data that comes with the program is: installed beside it, or in its source tree.
std::vector<fs::path> dataFolders(const std::string& folder, const std::string& probe) {
  std::vector<fs::path> folders;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) return folders;
  if (fs::is_directory(self.parent_path() / "../share/leggen" / folder, error))
    folders.push_back((self.parent_path() / "../share/leggen" / folder).lexically_normal());
  for (fs::path dir = self.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path())
    if (fs::exists(dir / folder / probe, error)) {
      folders.push_back(dir / folder);
      break;
    }
  return folders;
}

}  // namespace

std::string robotArgument(const std::string& given) {
  return dataFileArgument(given, "robots", "tetra_l3j.json", "--robot", "robot");
}

std::string dataFileArgument(const std::string& given, const std::string& folderName,
                             const std::string& probe, const std::string& flag, const std::string& what) {
  std::error_code error;
  if (given.find('/') != std::string::npos || given.ends_with(".json") || fs::exists(given, error))
    return given;
  std::vector<std::string> names;
  for (const fs::path& folder : dataFolders(folderName, probe)) {
    const fs::path file = folder / (given + ".json");
    if (fs::is_regular_file(file, error)) return file.string();
    for (const auto& entry : fs::directory_iterator(folder, error))
      if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError(flag + " " + given + ": no such file, and no " + what +
                   " of that name comes with the program" +
                   (known.empty() ? std::string() : " (" + known + ")"));
}

}  // namespace leggen::cli
