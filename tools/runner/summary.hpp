// The printed summary of a sim run (`activa sim`): goals and their times, falls, camera switches,
// throw-ins, the CPU per camera cycle and each component's statistics.
#pragma once

#include <string>

#include "tools/runner/sim_run.hpp"

namespace activa::tools {

std::string format_summary(const SimRunResult& r);

}  // namespace activa::tools
