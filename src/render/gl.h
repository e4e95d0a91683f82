/* The OpenGL core-profile API for the drawing code. The entry points are linked directly
 * from the backend's GL library (libOSMesa exports them all). */
#ifndef GV_GL_H
#define GV_GL_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#endif
