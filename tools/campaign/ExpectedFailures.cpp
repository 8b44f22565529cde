#include "tools/campaign/ExpectedFailures.h"

#include <fstream>
#include <sstream>

namespace vgr::campaign {

Result<ExpectedFailureList> readExpectedFailures(const std::string& path) {
    std::ifstream in(path);
    if (!in) return Result<ExpectedFailureList>::failure(path + ": cannot be read");
    ExpectedFailureList list;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        std::istringstream fields(line);
        std::string id, criterion;
        if (!(fields >> id) || id.front() == '#') continue;
        const std::string where = path + ":" + std::to_string(number) + ": ";
        if (!(fields >> criterion))
            return Result<ExpectedFailureList>::failure(where + "a scene id needs a criterion");
        if (list.count(id) != 0)
            return Result<ExpectedFailureList>::failure(where + "scene " + id + " listed twice");
        std::string note;
        std::getline(fields >> std::ws, note);
        list[id] = ExpectedFailure{criterion, note};
    }
    return list;
}

}  // namespace vgr::campaign
