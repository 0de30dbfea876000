#pragma once
// Copies of the KEMAR file edited with h5py (python3-h5py, in debian-packages.txt): other heads'
// grids, rates and distances for the tests. The edit keeps the file's netCDF layout so that
// libmysofa still reads it; `python_edit` sees the open file as `f`.
#include <cstdlib>
#include <string>

#include "binloc/hrtf/hrtf_set.h"

namespace binloc {
namespace testing {

/// Writes the edited copy to `path`; false when h5py is missing (the caller skips).
inline bool editedKemar(const std::string& path, const std::string& python_edit) {
  const std::string cmd = "/usr/bin/python3 -c \"import shutil, h5py; shutil.copy('" + std::string(kDefaultSofaPath) +
                          "', '" + path + "'); f = h5py.File('" + path + "', 'r+'); " + python_edit +
                          "; f.close()\" 2>/dev/null";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace testing
}  // namespace binloc
