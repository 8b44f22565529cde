#pragma once
// One connected cell for the window: the drivers built from a URI, started, and the real-time
// runtime on top of them. Destroying it stops the robot and joins every thread.

#include "app/CellConfiguration.h"
#include "core/runtime/RealtimeRuntime.h"
#include "drivers/DriverFactory.h"

#include <memory>
#include <string>

namespace vgr::app {

class CellSession {
  public:
    // Builds and starts everything, or says what failed; nothing is left running on failure.
    static Result<std::unique_ptr<CellSession>> open(const std::string& uri,
                                                     const AppOptions& options);
    ~CellSession();

    OperatorSession& session() { return *runtime_; }
    const std::string& uri() const { return uri_; }
    // The simulated cell behind the drivers (its ground truth), or nullptr for real hardware.
    const std::shared_ptr<sim::SimCell>& simCell() const { return drivers_.cell; }

  private:
    CellSession() = default;
    void installHandTarget();

    std::string uri_;
    DriverSet drivers_;
    std::unique_ptr<RealtimeRuntime> runtime_;
};

}  // namespace vgr::app
