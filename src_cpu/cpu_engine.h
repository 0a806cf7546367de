// The OpenMP engine. Plain C++ entry point; the physics comes from src_common.
#pragma once
#include <memory>

#include "solver/engine.h"
#include "solver/sim_setup.h"

namespace fsph {
std::unique_ptr<Engine> make_cpu_engine(const SimSetup& setup, const EngineOptions& opt);
}
