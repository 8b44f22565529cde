#include "core/common/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace vgr {

namespace {

Status failed(const std::string& path, const char* step, int error) {
    return Status::failure(path + ": cannot be written (" + step + ": " + std::strerror(error) +
                           "); the previous file, if any, is unchanged");
}

}  // namespace

Status writeFileAtomically(const std::string& path, const std::string& text) {
    // A unique name beside the target (two savers never share one), rw-r--r-- as the files
    // it replaces (mkostemp makes it private; reading the umask would change it process-wide).
    // The name is cut to fit NAME_MAX (255) with the suffix, so that any name that can be
    // saved can be saved this way.
    const std::filesystem::path target(path);
    const std::string name = target.filename().string();
    std::string temporary =
        (target.parent_path() / ("." + name.substr(0, std::min<std::size_t>(name.size(), 240))))
            .string() +
        ".XXXXXX";
    const int fd = ::mkostemp(temporary.data(), O_CLOEXEC);
    if (fd < 0) return failed(path, "open", errno);
    ::fchmod(fd, 0644);
    auto abandon = [&](const char* step) {
        const int error = errno;
        ::close(fd);
        ::unlink(temporary.c_str());
        return failed(path, step, error);
    };
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = ENOSPC;
            return abandon("write");
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) return abandon("fsync");
    if (::close(fd) != 0) {
        const int error = errno;
        ::unlink(temporary.c_str());
        return failed(path, "close", error);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int error = errno;
        ::unlink(temporary.c_str());
        return failed(path, "rename", error);
    }
    // The rename itself is durable once the folder is synced; a failure here leaves the new
    // file in place, so it is not reported.
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    const int dir =
        ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return Status::success();
}

}  // namespace vgr
