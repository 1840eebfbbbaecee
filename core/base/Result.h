#pragma once
// Result<T>: a value or an Error, in the spirit of std::expected (which g++ 12 lacks in C++20).
// Accessing the wrong alternative is a bug and throws std::logic_error.
#include "core/base/Error.h"

#include <stdexcept>
#include <utility>
#include <variant>

namespace scantag {

template <typename T>
class [[nodiscard]] Result {
public:
    Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}
    Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { check(true); return std::get<0>(v_); }
    const T& value() const& { check(true); return std::get<0>(v_); }
    T&& value() && { check(true); return std::get<0>(std::move(v_)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const { check(false); return std::get<1>(v_); }

private:
    void check(bool wantValue) const {
        if (ok() != wantValue)
            throw std::logic_error(wantValue ? "Result: value() on an error: " + std::get<1>(v_).describe()
                                             : "Result: error() on a value");
    }
    std::variant<T, Error> v_;
};

// Result<void>: success or an Error.
template <>
class [[nodiscard]] Result<void> {
public:
    Result() = default;
    Result(Error error) : err_(std::move(error)), ok_(false) {}
    bool ok() const { return ok_; }
    explicit operator bool() const { return ok_; }
    const Error& error() const {
        if (ok_) throw std::logic_error("Result: error() on a value");
        return err_;
    }

private:
    Error err_;
    bool ok_ = true;
};

using Status = Result<void>;

} // namespace scantag
