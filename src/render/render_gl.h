/* render_gl.h - the OpenGL 4.5 core entry points of the drawing code (internal), through a table.
 * Nothing links libGL or libOSMesa: the context backend (render_ctx_*.c) opens its library at
 * renderer creation (dlopen) and resolves every function below through its GetProcAddress into an
 * rr_gl_api; making a context current binds its table to the calling thread, so several renderers
 * (and backends) can share a thread. A command that draws nothing never loads the GL stack.
 * A GL function the drawing code starts to use goes into RR_GL_FUNCS (and a #define below);
 * until then the call does not compile (no prototypes are declared). */
#ifndef RR_RENDER_GL_H
#define RR_RENDER_GL_H

#include <GL/glcorearb.h>

/* X(type of the pointer, name without the gl prefix) */
#define RR_GL_FUNCS(X)                                                                             \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                                       \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                                         \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                                             \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                                   \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                                 \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                                           \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                                   \
    X(PFNGLBLENDCOLORPROC, BlendColor)                                                             \
    X(PFNGLBLENDFUNCPROC, BlendFunc)                                                               \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                                   \
    X(PFNGLBUFFERDATAPROC, BufferData)                                                             \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                                       \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                                     \
    X(PFNGLCLEARPROC, Clear)                                                                       \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                                             \
    X(PFNGLCLEARDEPTHPROC, ClearDepth)                                                             \
    X(PFNGLCOLORMASKPROC, ColorMask)                                                               \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                                       \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                       \
    X(PFNGLCREATESHADERPROC, CreateShader)                                                         \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                                       \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                             \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                       \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                                           \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                                         \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                                     \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                             \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                                               \
    X(PFNGLDEPTHMASKPROC, DepthMask)                                                               \
    X(PFNGLDISABLEPROC, Disable)                                                                   \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                                             \
    X(PFNGLDRAWBUFFERPROC, DrawBuffer)                                                             \
    X(PFNGLDRAWELEMENTSPROC, DrawElements)                                                         \
    X(PFNGLENABLEPROC, Enable)                                                                     \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                                   \
    X(PFNGLFINISHPROC, Finish)                                                                     \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                                   \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                                         \
    X(PFNGLFRONTFACEPROC, FrontFace)                                                               \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                                             \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                                   \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                                 \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                                           \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                                   \
    X(PFNGLGETERRORPROC, GetError)                                                                 \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                                           \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                               \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                         \
    X(PFNGLGETRENDERBUFFERPARAMETERIVPROC, GetRenderbufferParameteriv)                             \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                                 \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                           \
    X(PFNGLGETSTRINGPROC, GetString)                                                               \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                             \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                           \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                           \
    X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                                       \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                                             \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                                             \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                                           \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)                     \
    X(PFNGLSCISSORPROC, Scissor)                                                                   \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                         \
    X(PFNGLSTENCILFUNCPROC, StencilFunc)                                                           \
    X(PFNGLSTENCILOPPROC, StencilOp)                                                               \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                                             \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                                       \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                                               \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                                               \
    X(PFNGLUNIFORM3FPROC, Uniform3f)                                                               \
    X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                                                 \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                                                 \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                                             \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                                           \
    X(PFNGLVIEWPORTPROC, Viewport)

typedef struct rr_gl_api {
#define RR_GL_FIELD_(type, name) type name;
    RR_GL_FUNCS(RR_GL_FIELD_)
#undef RR_GL_FIELD_
} rr_gl_api;

/* the table of the context current on this thread (set by rr_gl_api_bind) */
extern _Thread_local const rr_gl_api *rr_gl_cur;

#define glActiveTexture (rr_gl_cur->ActiveTexture)
#define glAttachShader (rr_gl_cur->AttachShader)
#define glBindBuffer (rr_gl_cur->BindBuffer)
#define glBindFramebuffer (rr_gl_cur->BindFramebuffer)
#define glBindRenderbuffer (rr_gl_cur->BindRenderbuffer)
#define glBindTexture (rr_gl_cur->BindTexture)
#define glBindVertexArray (rr_gl_cur->BindVertexArray)
#define glBlendColor (rr_gl_cur->BlendColor)
#define glBlendFunc (rr_gl_cur->BlendFunc)
#define glBlitFramebuffer (rr_gl_cur->BlitFramebuffer)
#define glBufferData (rr_gl_cur->BufferData)
#define glBufferSubData (rr_gl_cur->BufferSubData)
#define glCheckFramebufferStatus (rr_gl_cur->CheckFramebufferStatus)
#define glClear (rr_gl_cur->Clear)
#define glClearDepth (rr_gl_cur->ClearDepth)
#define glClearColor (rr_gl_cur->ClearColor)
#define glColorMask (rr_gl_cur->ColorMask)
#define glCompileShader (rr_gl_cur->CompileShader)
#define glCreateProgram (rr_gl_cur->CreateProgram)
#define glCreateShader (rr_gl_cur->CreateShader)
#define glDeleteBuffers (rr_gl_cur->DeleteBuffers)
#define glDeleteFramebuffers (rr_gl_cur->DeleteFramebuffers)
#define glDeleteProgram (rr_gl_cur->DeleteProgram)
#define glDeleteRenderbuffers (rr_gl_cur->DeleteRenderbuffers)
#define glDeleteShader (rr_gl_cur->DeleteShader)
#define glDeleteTextures (rr_gl_cur->DeleteTextures)
#define glDeleteVertexArrays (rr_gl_cur->DeleteVertexArrays)
#define glDepthFunc (rr_gl_cur->DepthFunc)
#define glDepthMask (rr_gl_cur->DepthMask)
#define glDisable (rr_gl_cur->Disable)
#define glDrawArrays (rr_gl_cur->DrawArrays)
#define glDrawBuffer (rr_gl_cur->DrawBuffer)
#define glDrawElements (rr_gl_cur->DrawElements)
#define glEnable (rr_gl_cur->Enable)
#define glEnableVertexAttribArray (rr_gl_cur->EnableVertexAttribArray)
#define glFinish (rr_gl_cur->Finish)
#define glFramebufferRenderbuffer (rr_gl_cur->FramebufferRenderbuffer)
#define glFramebufferTexture2D (rr_gl_cur->FramebufferTexture2D)
#define glFrontFace (rr_gl_cur->FrontFace)
#define glGenBuffers (rr_gl_cur->GenBuffers)
#define glGenFramebuffers (rr_gl_cur->GenFramebuffers)
#define glGenRenderbuffers (rr_gl_cur->GenRenderbuffers)
#define glGenTextures (rr_gl_cur->GenTextures)
#define glGenVertexArrays (rr_gl_cur->GenVertexArrays)
#define glGetError (rr_gl_cur->GetError)
#define glGetIntegerv (rr_gl_cur->GetIntegerv)
#define glGetProgramInfoLog (rr_gl_cur->GetProgramInfoLog)
#define glGetProgramiv (rr_gl_cur->GetProgramiv)
#define glGetRenderbufferParameteriv (rr_gl_cur->GetRenderbufferParameteriv)
#define glGetShaderInfoLog (rr_gl_cur->GetShaderInfoLog)
#define glGetShaderiv (rr_gl_cur->GetShaderiv)
#define glGetString (rr_gl_cur->GetString)
#define glGetUniformLocation (rr_gl_cur->GetUniformLocation)
#define glLinkProgram (rr_gl_cur->LinkProgram)
#define glPixelStorei (rr_gl_cur->PixelStorei)
#define glPolygonOffset (rr_gl_cur->PolygonOffset)
#define glReadBuffer (rr_gl_cur->ReadBuffer)
#define glReadPixels (rr_gl_cur->ReadPixels)
#define glRenderbufferStorage (rr_gl_cur->RenderbufferStorage)
#define glRenderbufferStorageMultisample (rr_gl_cur->RenderbufferStorageMultisample)
#define glScissor (rr_gl_cur->Scissor)
#define glShaderSource (rr_gl_cur->ShaderSource)
#define glStencilFunc (rr_gl_cur->StencilFunc)
#define glStencilOp (rr_gl_cur->StencilOp)
#define glTexImage2D (rr_gl_cur->TexImage2D)
#define glTexParameteri (rr_gl_cur->TexParameteri)
#define glUniform1f (rr_gl_cur->Uniform1f)
#define glUniform1i (rr_gl_cur->Uniform1i)
#define glUniform3f (rr_gl_cur->Uniform3f)
#define glUniformMatrix3fv (rr_gl_cur->UniformMatrix3fv)
#define glUniformMatrix4fv (rr_gl_cur->UniformMatrix4fv)
#define glUseProgram (rr_gl_cur->UseProgram)
#define glVertexAttribPointer (rr_gl_cur->VertexAttribPointer)
#define glViewport (rr_gl_cur->Viewport)

#endif
