#include "leggen/common/version.h"

namespace leggen {

const char* versionString() { return LEGGEN_VERSION; }

}  // namespace leggen
