#include "core/common/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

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
    const std::string temporary = path + ".part";
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return failed(path, "open", errno);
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
