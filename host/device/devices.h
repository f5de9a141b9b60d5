// OpenCL platforms and devices: listing them, judging which are usable, choosing one.
#pragma once

#include <string>
#include <vector>

#include "device/opencl.h"

namespace spectrace {

struct DeviceEntry {
    int index = 0;  // position in the listing: platform by platform, device by device
    cl::Platform platform;
    cl::Device device;
    std::string name;
    std::string platform_name;
    std::string type;          // "CPU", "GPU", "accelerator", ...
    std::string version;       // device OpenCL version string
    std::string driver;        // driver version
    bool fp64 = false;         // cl_khr_fp64
    bool usable = false;
    std::string why_unusable;  // empty when usable
};

// Every device of every platform. Throws NoDeviceError when there is no platform at all.
std::vector<DeviceEntry> list_devices();

// The device `selector` names: "" is the first usable device, a number is an index in the listing,
// anything else a case-insensitive substring of "platform: device". Throws NoDeviceError, listing
// what exists, when nothing usable matches.
DeviceEntry choose_device(const std::string& selector);

// A printable table of the listing, usable devices marked.
std::string describe_devices(const std::vector<DeviceEntry>& devices);

}  // namespace spectrace
