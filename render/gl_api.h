#pragma once
// The system GL headers with prototypes. libOSMesa exports every gl* function, so no loader
// is needed, and libGL must never be linked beside it (DESIGN §3). Include this first.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
