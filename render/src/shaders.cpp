#include "shaders.hpp"

#include "poecal/render/renderer.hpp"

#include <fmt/format.h>

#include <string>

namespace poecal::render {

namespace {

// Lights are in view space: the key from the upper left behind the viewer,
// a weaker fill from the right, a rim light from above behind the robot that
// lifts its outline off the background, and a sky-to-ground ambient term so
// that surfaces facing away from all of them still show their shape. They
// are worked out per vertex, for both sides of the surface: llvmpipe spent a
// quarter of a frame lighting fragments, and the meshes are fine enough
// (a few pixels a triangle) that per-vertex light looks the same.
constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;
uniform mat4 model_view;
uniform mat3 normal_matrix;
uniform mat4 projection;
uniform vec4 tint;        // alpha < 0: the vertex colours
uniform bool true_color;  // a surface facing the viewer shows the albedo, no highlight
out vec3 v_front;         // linear colour, lit, of the side the normal points out of
out vec3 v_back;
out float v_alpha;
const vec3 kKey = vec3(-0.4319, 0.5939, 0.6788);   // normalize(-0.40, 0.55, 0.73)
const vec3 kFill = vec3(0.7497, -0.0500, 0.6597);  // normalize(0.75, -0.05, 0.66)
const vec3 kRim = vec3(0.2873, 0.5747, -0.7663);   // normalize(0.30, 0.60, -0.80)
float diffuse(vec3 n) {
  return 0.20 + 0.08 * n.y + 0.75 * max(dot(n, kKey), 0.0) + 0.28 * max(dot(n, kFill), 0.0) +
         0.30 * max(dot(n, kRim), 0.0);
}
vec3 lit(vec3 albedo, vec3 n, vec3 v) {
  if (true_color) return albedo * diffuse(n) / diffuse(v);  // over what a surface turned to the eye would get
  return albedo * diffuse(n) + vec3(0.18 * pow(max(dot(n, normalize(kKey + v)), 0.0), 48.0));
}
void main() {
  vec4 p = model_view * vec4(position, 1.0);
  vec3 n = normalize(normal_matrix * normal);
  vec3 v = normalize(-p.xyz);
  vec4 base = tint.a >= 0.0 ? tint : color;
  vec3 albedo = base.rgb * base.rgb;  // sRGB to linear, gamma 2
  v_front = lit(albedo, n, v);
  v_back = lit(albedo, -n, v);
  v_alpha = base.a;
  gl_Position = projection * p;
}
)";

constexpr const char* kMeshFragment = R"(#version 330 core
in vec3 v_front;
in vec3 v_back;
in float v_alpha;
uniform float opacity;
out vec4 out_color;
void main() {
  vec3 c = sqrt(clamp(gl_FrontFacing ? v_front : v_back, 0.0, 1.0));  // to sRGB
  float a = opacity * v_alpha;
  out_color = vec4(a * c, a);  // premultiplied, so that resolving keeps edge coverage
}
)";

// The floor: unlit, a light grey with grid lines one pixel wide whatever the
// distance (fwidth), darkened by the contact shadow, fading out at its edge.
constexpr const char* kFloorVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 model;
uniform mat4 view_projection;
out vec2 v_world;  // x, y on the floor
out vec2 v_local;  // [-1, 1]^2 over the floor square
void main() {
  vec4 w = model * vec4(position, 1.0);
  v_world = w.xy;
  v_local = position.xy;
  gl_Position = view_projection * w;
}
)";

constexpr const char* kFloorFragment = R"(#version 330 core
in vec2 v_world;
in vec2 v_local;
uniform float grid;  // metres between lines
uniform sampler2D shadow;
out vec4 out_color;
const float kFloor = 0.94;  // sRGB
const float kLine = 0.84;
const float kShadow = 0.55;  // the darkest the shadow makes the floor, as a fraction
void main() {
  vec2 g = v_world / grid;
  vec2 d = abs(fract(g - 0.5) - 0.5) / fwidth(g);
  float line = 1.0 - clamp(min(d.x, d.y), 0.0, 1.0);
  float c = mix(kFloor, kLine, line);
  c *= 1.0 - kShadow * texture(shadow, 0.5 * v_local + 0.5).r;
  float r = length(v_local);
  float a = 1.0 - smoothstep(0.55, 1.0, r);
  out_color = vec4(vec3(a * c), a);  // premultiplied
}
)";

// One triangle over the whole target; each fragment averages its pixel's
// colour samples (premultiplied, so edges keep their coverage) and keeps
// sample 0 of depth, which only orders the layers. glBlitFramebuffer does the
// same, but llvmpipe compiles its blit shaders anew in every process, where
// this program's come from Mesa's shader cache: 40 ms less for the first frame.
constexpr const char* kResolveVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

constexpr const char* kResolveFragment = R"(#version 330 core
uniform sampler2DMS color_samples;
uniform sampler2DMS depth_samples;
uniform int samples;
out vec4 out_color;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < samples; ++i) sum += texelFetch(color_samples, p, i);
  out_color = sum / float(samples);
  gl_FragDepth = texelFetch(depth_samples, p, 0).r;
}
)";

GLuint compile(GLenum stage, const std::string& source, const char* name) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw RenderError(fmt::format("the {} shader does not compile: {}", name, log));
  }
  return shader;
}

GlProgram link(const std::string& vertex, const std::string& fragment, const char* name) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, name);
  GlProgram program(glCreateProgram());
  glAttachShader(program.get(), vs);
  glAttachShader(program.get(), fs);
  glLinkProgram(program.get());
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program.get(), sizeof log, nullptr, log);
    throw RenderError(fmt::format("the {} program does not link: {}", name, log));
  }
  return program;
}

}  // namespace

GlProgram make_mesh_program() { return link(kMeshVertex, kMeshFragment, "mesh"); }

GlProgram make_floor_program() { return link(kFloorVertex, kFloorFragment, "floor"); }

GlProgram make_resolve_program() { return link(kResolveVertex, kResolveFragment, "resolve"); }

}  // namespace poecal::render
