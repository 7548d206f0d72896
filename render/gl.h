#pragma once
// The one place that includes the GL headers. Prototypes come from glext.h and
// resolve to libOSMesa, which exports the whole GL API (no loader needed).
// Only the sources of libsnowdem_gl.so include it (render/CMakeLists.txt):
// snowdem_render and the binaries do not link OSMesa, so a gl* call outside
// the module does not link.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
