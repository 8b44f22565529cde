#pragma once
// The campaign's expected failures: the scenes that fail today, each by id with the criterion it
// fails and the figure measured when it was listed. One readable text file, a scene a line:
//
//   # id         criterion        measured   class / note
//   s2026-004    lateral_rms_mm   4.21       loop/rect/twins
//
// Blank lines and lines starting with '#' are comments; the fields after the criterion are for
// the reader. A listed scene that passes, or that no longer fails on its criterion, is a
// mismatch as much as an unlisted scene that fails: the list must say what fails.

#include "core/common/Status.h"

#include <map>
#include <string>

namespace vgr::campaign {

struct ExpectedFailure {
    std::string criterion;
    std::string note;  // the rest of the line
};

using ExpectedFailureList = std::map<std::string, ExpectedFailure>;  // by scene id

Result<ExpectedFailureList> readExpectedFailures(const std::string& path);

}  // namespace vgr::campaign
