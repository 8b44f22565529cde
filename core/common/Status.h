#pragma once
// Results that cross module and driver boundaries: a value or a message that says what is wrong
// and where. Exceptions stop at the boundary that produced them and become one of these.

#include <optional>
#include <string>
#include <utility>

namespace vgr {

class Status {
  public:
    static Status success() { return Status{}; }
    static Status failure(std::string message) { return Status{std::move(message)}; }

    bool ok() const { return !message_.has_value(); }
    explicit operator bool() const { return ok(); }
    const std::string& message() const {
        static const std::string kEmpty;
        return message_ ? *message_ : kEmpty;
    }

  private:
    Status() = default;
    explicit Status(std::string message) : message_(std::move(message)) {}
    std::optional<std::string> message_;
};

template <class T>
class Result {
  public:
    Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
    static Result failure(std::string message) { return Result{Failure{std::move(message)}}; }

    bool ok() const { return value_.has_value(); }
    explicit operator bool() const { return ok(); }
    const T& value() const& { return *value_; }
    T& value() & { return *value_; }
    T&& value() && { return std::move(*value_); }
    const T* operator->() const { return &*value_; }
    T* operator->() { return &*value_; }
    const std::string& error() const { return error_; }
    Status status() const { return ok() ? Status::success() : Status::failure(error_); }

  private:
    struct Failure {
        std::string message;
    };
    explicit Result(Failure f) : error_(std::move(f.message)) {}
    std::optional<T> value_;
    std::string error_;
};

}  // namespace vgr
