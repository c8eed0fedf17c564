#pragma once
// An Embree device whose errors arrive as C++ exceptions (target whitted::embree).
//
// Embree reports errors through a callback that must not throw (it is called from C code), so
// the callback keeps the message and `check` turns the device's error code into an EmbreeError
// after each call that can fail. The device also counts the bytes Embree allocates, so scenes
// can report their memory.

#if defined(WHITTED_EMBREE4)
#include <embree4/rtcore.h>
#else
#include <embree3/rtcore.h>
#endif

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace whitted {

class EmbreeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A build stopped by its cancel flag (EmbreeScene's `cancel`): nothing is wrong.
class EmbreeBuildCancelled : public EmbreeError {
public:
    using EmbreeError::EmbreeError;
};

inline const char* describe(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE: return "no error";
        case RTC_ERROR_UNKNOWN: return "unknown error";
        case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
        case RTC_ERROR_CANCELLED: return "cancelled";
        default: return "error";
    }
}

class EmbreeDevice {
public:
    /// `config` is Embree's device configuration string (e.g. "threads=2").
    explicit EmbreeDevice(const char* config = "") : state_(std::make_unique<State>()) {
        device_ = rtcNewDevice(config);
        if (!device_) {
            throw EmbreeError(std::string("Embree: cannot create a device with configuration '") + (config ? config : "") +
                              "': " + describe(rtcGetDeviceError(nullptr)));
        }
        rtcSetDeviceErrorFunction(device_, &on_error, state_.get());
        rtcSetDeviceMemoryMonitorFunction(device_, &on_memory, state_.get());
    }
    ~EmbreeDevice() {
        if (device_) rtcReleaseDevice(device_);
    }
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return device_; }

    /// Throws EmbreeError naming `what` and Embree's message if the last calls failed.
    void check(const char* what) const {
        const RTCError code = rtcGetDeviceError(device_);
        if (code == RTC_ERROR_NONE) return;
        std::string message;
        {
            std::lock_guard<std::mutex> lock(state_->mutex);
            message.swap(state_->message);
        }
        throw EmbreeError(std::string("Embree: ") + what + ": " + describe(code) + (message.empty() ? "" : " (" + message + ")"));
    }

    /// Forgets the device's pending error and message (one whose cause is known, such as the
    /// RTC_ERROR_CANCELLED of a build stopped on purpose), so that the next check sees its own.
    void discard_error() const {
        (void)rtcGetDeviceError(device_);
        std::lock_guard<std::mutex> lock(state_->mutex);
        state_->message.clear();
    }

    /// Bytes Embree currently holds on this device.
    std::int64_t bytes_in_use() const { return state_->bytes.load(std::memory_order_relaxed); }

private:
    struct State {
        std::mutex mutex;
        std::string message;
        std::atomic<std::int64_t> bytes{0};
    };

    static void on_error(void* user, RTCError, const char* message) {
        auto* state = static_cast<State*>(user);
        std::lock_guard<std::mutex> lock(state->mutex);
        state->message = message ? message : "";
    }
    static bool on_memory(void* user, ssize_t bytes, bool /*post*/) {
        static_cast<State*>(user)->bytes.fetch_add(std::int64_t(bytes), std::memory_order_relaxed);
        return true;
    }

    std::unique_ptr<State> state_;
    RTCDevice device_ = nullptr;
};

}  // namespace whitted
