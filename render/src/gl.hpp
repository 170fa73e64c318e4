// OpenGL 3.3 core declarations. libOSMesa exports every GL entry point
// itself, so the prototypes link against it directly: no loader, no libGL
// (whose GLX dispatch would need a display).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
