// MJCF text compiled by MuJoCo 2.2 from memory (no file on disk).
#pragma once

#include <string>

#include <mujoco/mujoco.h>

namespace leggen::mujoco_bench {

/// The compiled model; the caller frees it with mj_deleteModel.
/// @throws std::runtime_error with MuJoCo's message if it does not compile.
mjModel* compileMjcf(const std::string& xml);

}  // namespace leggen::mujoco_bench
