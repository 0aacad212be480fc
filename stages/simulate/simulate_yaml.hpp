#pragma once
// The YAML adapter of the generator: reads a generator file
// (config/simulate.yaml; docs/stages/simulate.md) into StudySimParams. Every
// key has the default of params.hpp; an unknown key, a wrong type or an
// invalid value is a ConfigError naming the file, the line and the key.

#include <filesystem>

#include "stages/simulate/params.hpp"

namespace quadwalk::simulate {

StudySimParams load_generator_file(const std::filesystem::path& file);

}  // namespace quadwalk::simulate
