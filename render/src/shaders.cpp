#include "shaders.hpp"

#include "poecal/render/renderer.hpp"

#include <fmt/format.h>

#include <string>

namespace poecal::render {

namespace {

constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;
uniform mat4 model_view;
uniform mat3 normal_matrix;
uniform mat4 projection;
uniform vec4 tint;  // alpha < 0: the vertex colours
out vec3 v_position;
out vec3 v_normal;
out vec4 v_albedo;  // linear
void main() {
  vec4 p = model_view * vec4(position, 1.0);
  v_position = p.xyz;
  v_normal = normal_matrix * normal;
  vec4 base = tint.a >= 0.0 ? tint : color;
  v_albedo = vec4(base.rgb * base.rgb, base.a);  // sRGB to linear, gamma 2
  gl_Position = projection * p;
}
)";

// Lights are in view space: the key from the upper left behind the viewer,
// a weaker fill from the right, and a sky-to-ground ambient term so that
// surfaces facing away from both lights still show their shape.
constexpr const char* kMeshFragment = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
in vec4 v_albedo;
uniform float opacity;
out vec4 out_color;
const vec3 kKey = vec3(-0.4319, 0.5939, 0.6788);   // normalize(-0.40, 0.55, 0.73)
const vec3 kFill = vec3(0.7497, -0.0500, 0.6597);  // normalize(0.75, -0.05, 0.66)
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(-v_position);
  float ambient = 0.20 + 0.08 * n.y;
  float diffuse = 0.75 * max(dot(n, kKey), 0.0) + 0.28 * max(dot(n, kFill), 0.0);
  float specular = 0.18 * pow(max(dot(n, normalize(kKey + v)), 0.0), 48.0);
  vec3 c = sqrt(clamp(v_albedo.rgb * (ambient + diffuse) + vec3(specular), 0.0, 1.0));  // to sRGB
  float a = opacity * v_albedo.a;
  out_color = vec4(a * c, a);  // premultiplied, so that resolving keeps edge coverage
}
)";

constexpr const char* kCompositeVertex = R"(#version 330 core
void main() {
  // one triangle that covers the viewport
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);
}
)";

/// The composite shader for n layers, written out: fetch, an odd-even
/// transposition sorting network (nearest first; ties keep the layer order),
/// blend front to back.
std::string composite_fragment(int n) {
  std::string s = R"(#version 330 core
uniform sampler2DArray colors;
uniform sampler2DArray depths;
uniform vec4 background;  // premultiplied
out vec4 out_color;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 t;
  float u;
)";
  for (int i = 0; i < n; ++i) s.insert(s.find("out vec4"), fmt::format("uniform ivec4 rect{};  // x0, y0, x1, y1\n", i));
  // outside its rectangle a layer was not drawn this frame: empty
  for (int i = 0; i < n; ++i)
    s += fmt::format("  vec4 c{0} = vec4(0.0);\n  float d{0} = 1.0;\n"
                     "  if (all(greaterThanEqual(p, rect{0}.xy)) && all(lessThan(p, rect{0}.zw))) {{\n"
                     "    c{0} = texelFetch(colors, ivec3(p, {0}), 0);\n"
                     "    if (c{0}.a > 0.0) d{0} = texelFetch(depths, ivec3(p, {0}), 0).r;\n  }}\n", i);
  for (int pass = 0; pass < n; ++pass)
    for (int i = pass % 2; i + 1 < n; i += 2)
      s += fmt::format("  if (d{1} < d{0}) {{ u = d{0}; d{0} = d{1}; d{1} = u; t = c{0}; c{0} = c{1}; c{1} = t; }}\n", i,
                       i + 1);
  s += "  vec4 acc = c0;\n";
  for (int i = 1; i < n; ++i) s += fmt::format("  acc += (1.0 - acc.a) * c{};\n", i);
  s += "  out_color = acc + (1.0 - acc.a) * background;\n}\n";
  return s;
}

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

GlProgram make_composite_program(int layers) { return link(kCompositeVertex, composite_fragment(layers), "composite"); }

}  // namespace poecal::render
