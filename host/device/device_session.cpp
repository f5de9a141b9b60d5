#include "device/device_session.h"

namespace spectrace {

DeviceSession::DeviceSession(const std::string& selector, const std::string& cache_folder)
    : entry_(choose_device(selector)),
      context_(entry_.device),
      queue_(context_, entry_.device),
      programs_(cache_folder) {}

}  // namespace spectrace
