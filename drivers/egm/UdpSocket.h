#pragma once
// A POSIX IPv4 UDP socket for EGM: bound to a local port, receiving one datagram at a time with a
// timeout (and the kernel's receive time stamp, so a reply's latency counts the time the
// datagram waited in the socket), sending to an address. Move-only; closes on destruction.

#include "core/common/Status.h"

#include <netinet/in.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace vgr::egm {

// "HOST" (dotted quad or a name) and a port as a socket address, or why not.
Result<sockaddr_in> resolveIpv4(const std::string& host, std::uint16_t port);
std::string toString(const sockaddr_in& address);
bool sameHost(const sockaddr_in& a, const sockaddr_in& b);

class UdpSocket {
  public:
    // Binds `host:port` (host "" = every interface; port 0 = any free port).
    static Result<UdpSocket> bind(const std::string& host, std::uint16_t port);
    UdpSocket(UdpSocket&& other) noexcept;
    UdpSocket& operator=(UdpSocket&& other) noexcept;
    UdpSocket(const UdpSocket&) = delete;
    UdpSocket& operator=(const UdpSocket&) = delete;
    ~UdpSocket();

    struct Datagram {
        std::size_t size = 0;    // bytes stored in the buffer
        bool truncated = false;  // the datagram was larger than the buffer
        sockaddr_in from{};
        std::int64_t receivedNs = 0;  // CLOCK_REALTIME, kernel time stamp when available
    };
    // Waits up to `timeoutUs` microseconds for one datagram (0: do not wait).
    std::optional<Datagram> receive(std::span<std::uint8_t> buffer, std::int64_t timeoutUs);
    bool sendTo(std::span<const std::uint8_t> bytes, const sockaddr_in& to);
    std::uint16_t localPort() const;

  private:
    explicit UdpSocket(int fd) : fd_(fd) {}
    int fd_ = -1;
};

// CLOCK_REALTIME in nanoseconds, the clock of Datagram::receivedNs.
std::int64_t realtimeNs();

}  // namespace vgr::egm
