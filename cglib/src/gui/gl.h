// Internal to cglib's viewer: the OpenGL 3.3 core API. Debian's libGL (glvnd) exports every
// core function, so the prototypes of Mesa's <GL/glcorearb.h> link directly against
// OpenGL::GL and no loader is needed.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
