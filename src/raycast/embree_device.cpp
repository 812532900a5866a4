// One Embree device per process. Embree reports errors twice: through the device's error callback
// (with a message) and as a per-thread error code read by rtcGetDeviceError. The callback must not
// throw through Embree's C frames, so it records the message per thread and throwIfEmbreeError()
// turns the pending code plus that message into a likeness::Error.
#include "raycast/embree_device.h"

#include <embree3/rtcore.h>

#include "core/error.h"

namespace likeness::raycast::detail {
namespace {

thread_local std::string lastMessage;

const char* errorName(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE:
            return "RTC_ERROR_NONE";
        case RTC_ERROR_UNKNOWN:
            return "RTC_ERROR_UNKNOWN";
        case RTC_ERROR_INVALID_ARGUMENT:
            return "RTC_ERROR_INVALID_ARGUMENT";
        case RTC_ERROR_INVALID_OPERATION:
            return "RTC_ERROR_INVALID_OPERATION";
        case RTC_ERROR_OUT_OF_MEMORY:
            return "RTC_ERROR_OUT_OF_MEMORY";
        case RTC_ERROR_UNSUPPORTED_CPU:
            return "RTC_ERROR_UNSUPPORTED_CPU";
        case RTC_ERROR_CANCELLED:
            return "RTC_ERROR_CANCELLED";
    }
    return "RTC_ERROR_?";
}

void onEmbreeError(void* /*userPtr*/, RTCError /*code*/, const char* message) {
    if (lastMessage.empty()) lastMessage = message ? message : "";
}

[[noreturn]] void throwEmbreeError(RTCError code, const std::string& context) {
    std::string message =
        "embree: " + std::string(errorName(code)) + ": " + (lastMessage.empty() ? "no message" : lastMessage);
    if (!context.empty()) message += " (" + context + ")";
    lastMessage.clear();
    throw Error(message);
}

// Owns the device for the lifetime of the process.
struct DeviceHolder {
    RTCDevice device = nullptr;

    DeviceHolder() {
        device = rtcNewDevice(nullptr);
        if (!device) throwEmbreeError(rtcGetDeviceError(nullptr), "creating the device");
        rtcSetDeviceErrorFunction(device, onEmbreeError, nullptr);
    }
    ~DeviceHolder() { rtcReleaseDevice(device); }
    DeviceHolder(const DeviceHolder&) = delete;
    DeviceHolder& operator=(const DeviceHolder&) = delete;
};

}  // namespace

RTCDeviceTy* embreeDevice() {
    static DeviceHolder holder;  // C++11 guarantees thread-safe one-time initialisation
    return holder.device;
}

void throwIfEmbreeError(const std::string& context) {
    const RTCError code = rtcGetDeviceError(embreeDevice());
    if (code != RTC_ERROR_NONE) throwEmbreeError(code, context);
    lastMessage.clear();
}

}  // namespace likeness::raycast::detail
