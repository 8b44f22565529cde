#include "drivers/egm/UdpSocket.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace vgr::egm {

std::int64_t realtimeNs() {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

Result<sockaddr_in> resolveIpv4(const std::string& host, std::uint16_t port) {
    using R = Result<sockaddr_in>;
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    if (host.empty() || host == "0.0.0.0") {
        a.sin_addr.s_addr = htonl(INADDR_ANY);
        return a;
    }
    if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) == 1) return a;
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* found = nullptr;
    if (const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found); rc != 0 || !found)
        return R::failure("host '" + host + "' is not an IPv4 address or a known name (" +
                          gai_strerror(rc) + ")");
    a.sin_addr = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
    freeaddrinfo(found);
    return a;
}

std::string toString(const sockaddr_in& address) {
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &address.sin_addr, text, sizeof text);
    return std::string(text) + ":" + std::to_string(ntohs(address.sin_port));
}

bool sameHost(const sockaddr_in& a, const sockaddr_in& b) {
    return a.sin_addr.s_addr == b.sin_addr.s_addr;
}

Result<UdpSocket> UdpSocket::bind(const std::string& host, std::uint16_t port) {
    using R = Result<UdpSocket>;
    auto address = resolveIpv4(host, port);
    if (!address) return R::failure(address.error());
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return R::failure(std::string("cannot open a UDP socket: ") + std::strerror(errno));
    UdpSocket s(fd);
    const int on = 1;
    // Kernel receive stamps; failure only loses the time spent queued from the latency figure.
    ::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
    if (::bind(fd, reinterpret_cast<const sockaddr*>(&address.value()), sizeof(sockaddr_in)) != 0)
        return R::failure("cannot bind UDP " + toString(address.value()) + ": " +
                          std::strerror(errno) +
                          (errno == EADDRINUSE ? " (another program uses this port)" : ""));
    return s;
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = other.fd_;
        other.fd_ = -1;
    }
    return *this;
}

UdpSocket::~UdpSocket() {
    if (fd_ >= 0) ::close(fd_);
}

std::optional<UdpSocket::Datagram> UdpSocket::receive(std::span<std::uint8_t> buffer,
                                                      std::int64_t timeoutUs) {
    pollfd p{fd_, POLLIN, 0};
    const timespec timeout{static_cast<time_t>(timeoutUs / 1'000'000),
                           static_cast<long>(timeoutUs % 1'000'000) * 1000};
    if (::ppoll(&p, 1, &timeout, nullptr) <= 0 || !(p.revents & POLLIN)) return std::nullopt;
    Datagram d;
    iovec io{buffer.data(), buffer.size()};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
    msghdr m{};
    m.msg_name = &d.from;
    m.msg_namelen = sizeof d.from;
    m.msg_iov = &io;
    m.msg_iovlen = 1;
    m.msg_control = control;
    m.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fd_, &m, MSG_DONTWAIT);
    if (n < 0) return std::nullopt;
    d.size = static_cast<std::size_t>(n);
    d.truncated = (m.msg_flags & MSG_TRUNC) != 0;
    d.receivedNs = 0;
    for (cmsghdr* c = CMSG_FIRSTHDR(&m); c != nullptr; c = CMSG_NXTHDR(&m, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
            timespec ts{};
            std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
            d.receivedNs = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
        }
    }
    if (d.receivedNs == 0) d.receivedNs = realtimeNs();
    return d;
}

bool UdpSocket::sendTo(std::span<const std::uint8_t> bytes, const sockaddr_in& to) {
    const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
                               reinterpret_cast<const sockaddr*>(&to), sizeof to);
    return n == static_cast<ssize_t>(bytes.size());
}

std::uint16_t UdpSocket::localPort() const {
    sockaddr_in a{};
    socklen_t len = sizeof a;
    if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return 0;
    return ntohs(a.sin_port);
}

}  // namespace vgr::egm
