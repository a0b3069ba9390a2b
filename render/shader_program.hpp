// GLSL programs for the renderer's passes: compile a vertex and a fragment shader and link
// them, with the compiler's log in the exception. Needs a current GL context.
#pragma once

namespace rs::render {

/// Compiles and links a GLSL 3.30 program from its two stages; returns the GL program name.
/// Throws std::runtime_error with the compile or link log.
unsigned linkShaderProgram(const char* vertex_source, const char* fragment_source);

/// The vertex shader of a pass over the whole target: one triangle from gl_VertexID (no
/// vertex buffer; draw 3 vertices with any vertex array bound); v_uv in [0, 1]² over the target.
extern const char* const kFullScreenVertex;

}  // namespace rs::render
