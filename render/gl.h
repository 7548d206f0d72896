#pragma once
// The one place that includes the GL headers. Prototypes come from glext.h and
// resolve to libOSMesa, which exports the whole GL API (no loader needed).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>
