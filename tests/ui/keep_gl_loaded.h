#pragma once
// LeakSanitizer names the library of a leak only if it is still loaded at exit; SDL unloads
// libGL (and with it Mesa's GLX driver) when its video subsystem quits, so leaks inside Mesa
// would be reported against an anonymous address that no suppression can match. Window
// tests pin the GL libraries (RTLD_NODELETE) so ui/lsan_suppressions.cpp applies.

#include <dlfcn.h>

namespace balance::testing {

inline void keepGlLibrariesLoaded() {
  for (const char* lib :
       {"libGL.so.1", "libGLX.so.0", "libGLX_mesa.so.0", "libGLdispatch.so.0", "libgallium_dri.so",
        "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", "libLLVM-15.so.1"}) {
    ::dlopen(lib, RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE);  // absent ones are skipped
  }
}

}  // namespace balance::testing
