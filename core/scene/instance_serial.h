#pragma once
// Identity of model objects for caches keyed by address.
#include <atomic>
#include <cstdint>

namespace easel {

// A number that tells one object from every other of the process: a copy gets a new one, an object moved
// into takes the source's and the source gets a new one. A cache keyed by an object's address (the
// renderer's GPU copies of primitives) compares it, so a new object at the address of a freed one is never
// taken for the freed one.
class InstanceSerial {
  public:
    InstanceSerial() : value_(next()) {}
    InstanceSerial(const InstanceSerial&) : value_(next()) {}
    InstanceSerial(InstanceSerial&& o) noexcept : value_(o.value_) { o.value_ = next(); }
    InstanceSerial& operator=(const InstanceSerial&) {
        value_ = next();
        return *this;
    }
    InstanceSerial& operator=(InstanceSerial&& o) noexcept {
        if (this != &o) {
            value_ = o.value_;
            o.value_ = next();
        }
        return *this;
    }
    uint64_t value() const { return value_; }

  private:
    static uint64_t next() {
        static std::atomic<uint64_t> counter{0};
        return ++counter;
    }
    uint64_t value_;
};

} // namespace easel
