#pragma once
#include <string>
#include <vector>

#include "forcedist/wrench.hpp"

namespace forcedist {

/// One row of a wrench series. A row that could not be read keeps its line
/// number and the reason in `error`, so that the rest can still be solved.
struct WrenchRow {
  int line = 0;      ///< 1-based line in the file
  double t = 0;      ///< s (NaN when unreadable)
  Wrench wrench;
  std::string error;
};

/// Reads `t,fx,fy,fz,nx,ny,nz[,px,py,pz]` (header required, columns in any
/// order, extra columns ignored). Rows without px,py,pz use `default_reference`.
/// Throws ConfigError for file-level problems (missing file, bad header).
std::vector<WrenchRow> readWrenchSeries(const std::string& path,
                                        const Vector3d& default_reference);
std::vector<WrenchRow> parseWrenchSeries(const std::string& text, const std::string& source_name,
                                         const Vector3d& default_reference);

}  // namespace forcedist
