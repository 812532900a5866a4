#pragma once
// The process-wide Embree device (module-internal; not installed). Declares Embree's opaque handle
// type so that this header stays free of Embree's headers.

#include <string>

struct RTCDeviceTy;  // Embree's device handle is RTCDeviceTy* (typedef RTCDevice in rtcore_device.h)

namespace likeness::raycast::detail {

// The one Embree device, created on first use (thread-safe) with its error callback registered.
// Throws likeness::Error("embree: <code>: <message>") if Embree cannot create it.
RTCDeviceTy* embreeDevice();

// Throws likeness::Error("embree: <code>: <message>") if an Embree call on this thread has failed since
// the last check (Embree keeps one error code per thread), naming `context` in the message.
void throwIfEmbreeError(const std::string& context);

}  // namespace likeness::raycast::detail
