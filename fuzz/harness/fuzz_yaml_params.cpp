// Parameter and scenario YAML: the parameter file (--params, ~params) and the simulator's scenario.
#include <stdexcept>

#include "binloc/io/pipeline_params.h"
#include "binloc/sim/scenario.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static binloc_fuzz::InputFile file;
  const std::string path = file.write(data, size);
  try {
    binloc::pipelineParamsFromYaml(path);
  } catch (const std::exception&) {
  }
  try {
    binloc::loadScenario(path);
  } catch (const std::exception&) {
  }
  return 0;
}
