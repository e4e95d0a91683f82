/* The OpenGL core-profile API for the drawing code, through a table of entry points that
 * each backend fills from its own loader (OSMesaGetProcAddress, eglGetProcAddress): OSMesa
 * and EGL (through GLVND) dispatch GL calls differently, and one module holds both, so the
 * calls cannot be linked to either library. gv_gl points at the table of the backend of
 * the framebuffer made current last (fb.h): one per backend, loaded once, since the entry
 * points do not depend on the context. A GL function the drawing code starts to use is
 * added to GV_GL_FUNCS. */
#ifndef GV_GL_H
#define GV_GL_H

#include <GL/glcorearb.h>

/* X(type, name): the function gl<name> of type <type>. */
#define GV_GL_FUNCS(X) \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture) \
    X(PFNGLATTACHSHADERPROC, AttachShader) \
    X(PFNGLBINDBUFFERPROC, BindBuffer) \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer) \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer) \
    X(PFNGLBINDTEXTUREPROC, BindTexture) \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray) \
    X(PFNGLBLENDFUNCPROC, BlendFunc) \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer) \
    X(PFNGLBUFFERDATAPROC, BufferData) \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus) \
    X(PFNGLCLEARPROC, Clear) \
    X(PFNGLCLEARCOLORPROC, ClearColor) \
    X(PFNGLCOMPILESHADERPROC, CompileShader) \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram) \
    X(PFNGLCREATESHADERPROC, CreateShader) \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers) \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram) \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers) \
    X(PFNGLDELETESHADERPROC, DeleteShader) \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures) \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays) \
    X(PFNGLDISABLEPROC, Disable) \
    X(PFNGLDRAWELEMENTSPROC, DrawElements) \
    X(PFNGLENABLEPROC, Enable) \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
    X(PFNGLFINISHPROC, Finish) \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
    X(PFNGLGENBUFFERSPROC, GenBuffers) \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers) \
    X(PFNGLGENTEXTURESPROC, GenTextures) \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays) \
    X(PFNGLGETERRORPROC, GetError) \
    X(PFNGLGETINTEGERVPROC, GetIntegerv) \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog) \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv) \
    X(PFNGLGETRENDERBUFFERPARAMETERIVPROC, GetRenderbufferParameteriv) \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog) \
    X(PFNGLGETSHADERIVPROC, GetShaderiv) \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) \
    X(PFNGLLINKPROGRAMPROC, LinkProgram) \
    X(PFNGLPIXELSTOREIPROC, PixelStorei) \
    X(PFNGLREADPIXELSPROC, ReadPixels) \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage) \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
    X(PFNGLSCISSORPROC, Scissor) \
    X(PFNGLSHADERSOURCEPROC, ShaderSource) \
    X(PFNGLTEXIMAGE1DPROC, TexImage1D) \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D) \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri) \
    X(PFNGLUNIFORM1FPROC, Uniform1f) \
    X(PFNGLUNIFORM1IPROC, Uniform1i) \
    X(PFNGLUNIFORM2FPROC, Uniform2f) \
    X(PFNGLUNIFORM3FPROC, Uniform3f) \
    X(PFNGLUSEPROGRAMPROC, UseProgram) \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer) \
    X(PFNGLVIEWPORTPROC, Viewport)

typedef struct {
#define GV_GL_MEMBER(type, name) type name;
    GV_GL_FUNCS(GV_GL_MEMBER)
#undef GV_GL_MEMBER
} gv_gl_table;

extern const gv_gl_table *gv_gl;

#define glActiveTexture gv_gl->ActiveTexture
#define glAttachShader gv_gl->AttachShader
#define glBindBuffer gv_gl->BindBuffer
#define glBindFramebuffer gv_gl->BindFramebuffer
#define glBindRenderbuffer gv_gl->BindRenderbuffer
#define glBindTexture gv_gl->BindTexture
#define glBindVertexArray gv_gl->BindVertexArray
#define glBlendFunc gv_gl->BlendFunc
#define glBlitFramebuffer gv_gl->BlitFramebuffer
#define glBufferData gv_gl->BufferData
#define glCheckFramebufferStatus gv_gl->CheckFramebufferStatus
#define glClear gv_gl->Clear
#define glClearColor gv_gl->ClearColor
#define glCompileShader gv_gl->CompileShader
#define glCreateProgram gv_gl->CreateProgram
#define glCreateShader gv_gl->CreateShader
#define glDeleteBuffers gv_gl->DeleteBuffers
#define glDeleteFramebuffers gv_gl->DeleteFramebuffers
#define glDeleteProgram gv_gl->DeleteProgram
#define glDeleteRenderbuffers gv_gl->DeleteRenderbuffers
#define glDeleteShader gv_gl->DeleteShader
#define glDeleteTextures gv_gl->DeleteTextures
#define glDeleteVertexArrays gv_gl->DeleteVertexArrays
#define glDisable gv_gl->Disable
#define glDrawElements gv_gl->DrawElements
#define glEnable gv_gl->Enable
#define glEnableVertexAttribArray gv_gl->EnableVertexAttribArray
#define glFinish gv_gl->Finish
#define glFramebufferRenderbuffer gv_gl->FramebufferRenderbuffer
#define glGenBuffers gv_gl->GenBuffers
#define glGenFramebuffers gv_gl->GenFramebuffers
#define glGenRenderbuffers gv_gl->GenRenderbuffers
#define glGenTextures gv_gl->GenTextures
#define glGenVertexArrays gv_gl->GenVertexArrays
#define glGetError gv_gl->GetError
#define glGetIntegerv gv_gl->GetIntegerv
#define glGetProgramInfoLog gv_gl->GetProgramInfoLog
#define glGetProgramiv gv_gl->GetProgramiv
#define glGetRenderbufferParameteriv gv_gl->GetRenderbufferParameteriv
#define glGetShaderInfoLog gv_gl->GetShaderInfoLog
#define glGetShaderiv gv_gl->GetShaderiv
#define glGetUniformLocation gv_gl->GetUniformLocation
#define glLinkProgram gv_gl->LinkProgram
#define glPixelStorei gv_gl->PixelStorei
#define glReadPixels gv_gl->ReadPixels
#define glRenderbufferStorage gv_gl->RenderbufferStorage
#define glRenderbufferStorageMultisample gv_gl->RenderbufferStorageMultisample
#define glScissor gv_gl->Scissor
#define glShaderSource gv_gl->ShaderSource
#define glTexImage1D gv_gl->TexImage1D
#define glTexImage2D gv_gl->TexImage2D
#define glTexParameteri gv_gl->TexParameteri
#define glUniform1f gv_gl->Uniform1f
#define glUniform1i gv_gl->Uniform1i
#define glUniform2f gv_gl->Uniform2f
#define glUniform3f gv_gl->Uniform3f
#define glUseProgram gv_gl->UseProgram
#define glVertexAttribPointer gv_gl->VertexAttribPointer
#define glViewport gv_gl->Viewport

#endif
