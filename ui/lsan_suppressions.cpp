// LeakSanitizer suppressions for the system libraries under the window and the off-screen
// renderer (sanitizer builds only: scripts/test.sh). Mesa (OSMesa, GLX, llvmpipe and its
// LLVM JIT), SDL, X11/xcb, D-Bus and fontconfig keep allocations for the process's lifetime
// by design and do not free them at exit; our own code is not suppressed.

#include <dlfcn.h>

#include <initializer_list>

namespace {

// LeakSanitizer names a leak's library only if it is still loaded at exit; SDL unloads libGL
// (and Mesa's GLX driver with it) when its video subsystem quits, so Mesa's leaks would be
// reported against an anonymous address no suppression matches. Sanitizer builds of the
// program pin the GL libraries (RTLD_NODELETE) before main, as the window tests do
// (tests/ui/keep_gl_loaded.h). Absent ones are skipped.
__attribute__((constructor)) void pinGlLibraries() {
  for (const char* lib :
       {"libGL.so.1", "libGLX.so.0", "libGLX_mesa.so.0", "libGLdispatch.so.0", "libgallium_dri.so",
        "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", "libLLVM-15.so.1"}) {
    ::dlopen(lib, RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE);
  }
}

}  // namespace

extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n"
         "leak:libGLX_mesa.so\n"
         "leak:libGLX.so\n"
         "leak:libGLdispatch.so\n"
         "leak:swrast_dri.so\n"
         "leak:libgallium\n"
         "leak:libLLVM\n"
         "leak:libSDL2\n"
         "leak:libX11.so\n"
         "leak:libxcb\n"
         "leak:libdbus-1.so\n"
         "leak:libfontconfig.so\n"
         "leak:libudev.so\n";
}

// The matched-suppressions summary goes to stderr at exit: the CLI tests read the program's
// stderr line by line (one line per error), and a sanitizer build must say what a normal one
// says. The leaks themselves are still checked; only the summary of the suppressed is quiet.
extern "C" const char* __lsan_default_options() {
  return "print_suppressions=0";
}
