#include "floor_pass.hpp"

#include "floor.hpp"
#include "gpu_mesh.hpp"
#include "shaders.hpp"

#include <vector>

namespace poecal::render {

std::vector<float> FloorPass::shadow_of(const DrawList& list) {
  std::vector<const GpuMesh*> meshes;
  std::vector<Eigen::Matrix4d> models;
  for (std::size_t l = 1; l < list.layers.size(); ++l)
    for (const DrawItem& item : list.layers[l])
      if (l < list.outlines.size()) {  // robots only, not triads and markers
        meshes.push_back(item.mesh);
        models.push_back(item.model);
      }
  return contact_shadow(*list.floor, meshes, models, kShadowTexels);
}

void FloorPass::upload_shadow(const std::vector<float>& shade) {
  if (!shadow_.get()) shadow_ = GlTexture::make();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadow_.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, kShadowTexels, kShadowTexels, 0, GL_RED, GL_FLOAT, shade.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void FloorPass::draw_band(const DrawList& list, const Eigen::Matrix4d& view_projection, const Rect& r) {
  const GLfloat clear_color[] = {0, 0, 0, 0};
  const GLfloat clear_depth = 1;
  glDisable(GL_SCISSOR_TEST);
  glClearBufferfv(GL_COLOR, 0, clear_color);
  glClearBufferfv(GL_DEPTH, 0, &clear_depth);
  glEnable(GL_SCISSOR_TEST);
  glScissor(r.x0, r.y0, r.width(), r.height());
  if (!program_.get()) program_ = make_floor_program();
  glUseProgram(program_.get());
  const DrawItem& floor = list.layers[0].front();
  const Eigen::Matrix4f m = floor.model.cast<float>(), vp = view_projection.cast<float>();
  glUniformMatrix4fv(program_.uniform("model"), 1, GL_FALSE, m.data());
  glUniformMatrix4fv(program_.uniform("view_projection"), 1, GL_FALSE, vp.data());
  glUniform1f(program_.uniform("grid"), static_cast<float>(list.floor->grid));
  glUniform1i(program_.uniform("shadow"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadow_.get());
  glDisable(GL_CULL_FACE);
  floor.mesh->draw();
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace poecal::render
