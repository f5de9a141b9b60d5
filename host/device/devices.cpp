#include "device/devices.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "util/errors.h"

namespace spectrace {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\0' || std::isspace(static_cast<unsigned char>(s.back())))) s.pop_back();
    return s;
}

std::string type_name(cl_device_type t) {
    if (t & CL_DEVICE_TYPE_CPU) return "CPU";
    if (t & CL_DEVICE_TYPE_GPU) return "GPU";
    if (t & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
    return "other";
}

}  // namespace

std::vector<DeviceEntry> list_devices() {
    std::vector<cl::Platform> platforms;
    try {
        cl::Platform::get(&platforms);
    } catch (const cl::Error& e) {
        throw NoDeviceError(fmt::format(
            "no OpenCL platform found ({} returned {}): install an OpenCL driver, e.g. PoCL for the CPU "
            "(apt-get install pocl-opencl-icd), and check OCL_ICD_VENDORS / /etc/OpenCL/vendors",
            e.what(), e.err()));
    }
    if (platforms.empty())
        throw NoDeviceError("no OpenCL platform found: install an OpenCL driver, e.g. apt-get install pocl-opencl-icd");
    std::vector<DeviceEntry> out;
    for (const auto& p : platforms) {
        std::vector<cl::Device> devices;
        try {
            p.getDevices(CL_DEVICE_TYPE_ALL, &devices);
        } catch (const cl::Error&) {
            continue;  // a platform without devices
        }
        for (const auto& d : devices) {
            DeviceEntry e;
            e.index = static_cast<int>(out.size());
            e.platform = p;
            e.device = d;
            e.platform_name = trim(p.getInfo<CL_PLATFORM_NAME>());
            e.name = trim(d.getInfo<CL_DEVICE_NAME>());
            e.type = type_name(d.getInfo<CL_DEVICE_TYPE>());
            e.version = trim(d.getInfo<CL_DEVICE_VERSION>());
            e.driver = trim(d.getInfo<CL_DRIVER_VERSION>());
            e.fp64 = d.getInfo<CL_DEVICE_EXTENSIONS>().find("cl_khr_fp64") != std::string::npos;
            if (!d.getInfo<CL_DEVICE_AVAILABLE>()) e.why_unusable = "not available";
            else if (!d.getInfo<CL_DEVICE_COMPILER_AVAILABLE>()) e.why_unusable = "no OpenCL C compiler";
            else if (e.version.rfind("OpenCL 1.0", 0) == 0 || e.version.rfind("OpenCL 1.1", 0) == 0)
                e.why_unusable = "needs OpenCL 1.2 or later";
            e.usable = e.why_unusable.empty();
            out.push_back(std::move(e));
        }
    }
    return out;
}

std::string describe_devices(const std::vector<DeviceEntry>& devices) {
    std::string s;
    for (const auto& d : devices) {
        s += fmt::format("  [{}] {} {}: {} ({}, {}, driver {}{})", d.index, d.usable ? "*" : " ", d.platform_name,
                         d.name, d.type, d.version, d.driver, d.fp64 ? ", fp64" : "");
        if (!d.usable) s += " -- unusable: " + d.why_unusable;
        s += '\n';
    }
    if (devices.empty()) s += "  (no devices)\n";
    return s;
}

DeviceEntry choose_device(const std::string& selector) {
    const auto devices = list_devices();
    const bool numeric = !selector.empty() && std::all_of(selector.begin(), selector.end(), ::isdigit);
    for (const auto& d : devices) {
        if (!d.usable) continue;
        if (selector.empty()) return d;
        if (numeric && std::to_string(d.index) == selector) return d;
        if (!numeric && lower(d.platform_name + ": " + d.name).find(lower(selector)) != std::string::npos) return d;
    }
    const std::string what = selector.empty() ? "no usable OpenCL device" : fmt::format("no usable OpenCL device matches \"{}\"", selector);
    throw NoDeviceError(fmt::format("{}; devices found (* = usable):\n{}", what, describe_devices(devices)));
}

}  // namespace spectrace
