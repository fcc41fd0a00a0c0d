#pragma once
// The type of a surface's GL function loader (SDL_GL_GetProcAddress, OSMesaGetProcAddress),
// without any GL header (ImGui's backend brings its own).

namespace balance::ui {

using GlProc = void (*)();
using GetProcAddressFn = GlProc (*)(const char* name);

}  // namespace balance::ui
