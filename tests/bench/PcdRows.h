#pragma once
// Rows for reading a recorded frame: our PCD reader against pcl::io::loadPCDFile (into
// PointXYZ, then into the CV_32FC3 cloud perception reads), on the same file, in turn; binary as
// the recorder writes it, and binary_compressed as PCL writes it.

#include "tests/bench/StageRows.h"

namespace vgr::bench {

void addPcdReadRows(const BenchFrames& frames, int repetitions, StageRows& out);

}  // namespace vgr::bench
