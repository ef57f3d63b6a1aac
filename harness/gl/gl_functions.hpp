// The OpenGL 3.3 core functions the harness calls, fetched at run time from whichever backend
// made the context (eglGetProcAddress, OSMesaGetProcAddress, glfwGetProcAddress): no libGL is
// linked, so one binary works with EGL and OSMesa. Call them as gl.Viewport(...).
#pragma once

#include <GL/glcorearb.h>

#include <functional>
#include <string>

namespace grader {

#define GRADER_GL_FUNCTIONS(X)                                                                        \
    X(PFNGLGETSTRINGPROC, GetString)                                                                  \
    X(PFNGLGETERRORPROC, GetError)                                                                    \
    X(PFNGLVIEWPORTPROC, Viewport)                                                                    \
    X(PFNGLSCISSORPROC, Scissor)                                                                      \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                                                \
    X(PFNGLCLEARPROC, Clear)                                                                          \
    X(PFNGLENABLEPROC, Enable)                                                                        \
    X(PFNGLDISABLEPROC, Disable)                                                                      \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                                                  \
    X(PFNGLFINISHPROC, Finish)                                                                        \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                              \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                                                \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                                      \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                                \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                                      \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                                      \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                                        \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                                    \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                                              \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                                    \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                                              \
    X(PFNGLCREATESHADERPROC, CreateShader)                                                            \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                                            \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                            \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                                          \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                              \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                                    \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                          \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                          \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                                            \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                              \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                            \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                                  \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                                                \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                                \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                                                  \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                                                  \
    X(PFNGLUNIFORM2FVPROC, Uniform2fv)                                                                \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                                                \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                                                    \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                                      \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                                \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                                      \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                                                \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                                          \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                                                \
    X(PFNGLBUFFERDATAPROC, BufferData)                                                                \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                                              \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                                      \
    X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, DisableVertexAttribArray)                                    \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                                                \
    X(PFNGLDRAWELEMENTSPROC, DrawElements)                                                            \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                                                \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                                              \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                                        \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                                              \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                                          \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                                          \
    X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)

struct GL {
#define GRADER_GL_DECLARE(type, name) type name = nullptr;
    GRADER_GL_FUNCTIONS(GRADER_GL_DECLARE)
#undef GRADER_GL_DECLARE

    // Fetches every function; the names of those the backend lacks, or empty.
    std::string load(const std::function<void*(const char*)>& get_proc_address);
};

}  // namespace grader
