// LeakSanitizer suppressions for the system libraries under the window and the off-screen
// renderer (sanitizer builds only: scripts/test.sh). Mesa (OSMesa, GLX, llvmpipe and its
// LLVM JIT), SDL, X11/xcb, D-Bus and fontconfig keep allocations for the process's lifetime
// by design and do not free them at exit; our own code is not suppressed.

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
