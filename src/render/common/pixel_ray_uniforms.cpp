// Camera uniforms for pixel_ray.glsl (see pixel_ray_uniforms.hpp).
#include "render/common/pixel_ray_uniforms.hpp"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>

namespace volfuse::render {

void set_pixel_ray_uniforms(GLuint program, const Camera& camera, int width, int height) {
    const CameraBasis basis = camera_basis(camera);
    const double aspect = double(width) / double(height);
    const double half = camera.projection == Projection::Perspective
                            ? std::tan(glm::radians(camera.fov_y_deg) * 0.5)
                            : camera.height * 0.5;
    auto loc = [&](const char* n) { return glGetUniformLocation(program, n); };
    glProgramUniform2f(program, loc("u_image_size"), float(width), float(height));
    glProgramUniform3fv(program, loc("u_eye"), 1, glm::value_ptr(glm::vec3(camera.eye)));
    glProgramUniform3fv(program, loc("u_right"), 1,
                        glm::value_ptr(glm::vec3(basis.right * half * aspect)));
    glProgramUniform3fv(program, loc("u_up"), 1, glm::value_ptr(glm::vec3(basis.up * half)));
    glProgramUniform3fv(program, loc("u_forward"), 1, glm::value_ptr(glm::vec3(basis.forward)));
}

} // namespace volfuse::render
