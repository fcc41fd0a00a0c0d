#include "ui/gl/gl_api.h"

#include <stdexcept>
#include <string>

namespace balance::ui {

void GlApi::load(GetProcAddressFn proc) {
  if (proc == nullptr) throw std::runtime_error("no GL getProcAddress function");
#define BALANCE_GL_LOAD(type, name)                \
  name = reinterpret_cast<type>(proc("gl" #name)); \
  if (name == nullptr) throw std::runtime_error("OpenGL function gl" #name " is missing");
  BALANCE_GL_FUNCTIONS(BALANCE_GL_LOAD)
#undef BALANCE_GL_LOAD
}

}  // namespace balance::ui
