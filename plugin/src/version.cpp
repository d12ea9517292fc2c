#include "jawsim/plugin/version.h"

#ifndef JAWSIM_VERSION
#error "JAWSIM_VERSION must be defined by the build (plugin/CMakeLists.txt)"
#endif

namespace jawsim::plugin {

const char* version() { return JAWSIM_VERSION; }

}  // namespace jawsim::plugin
