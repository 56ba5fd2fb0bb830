// Gradient shading: the GLSL copy of include/volfuse/shading.hpp (keep the two equal).
// gradient: world-space gradient of s; view_dir: unit vector from the sample to the eye.
// shading: (ambient, diffuse, specular, shininess).
const float kGradientEpsilon = 1e-3;

vec3 shade(vec4 shading, vec3 rgb, vec3 gradient, vec3 view_dir) {
    vec3 n = gradient * inversesqrt(dot(gradient, gradient) + kGradientEpsilon * kGradientEpsilon);
    float nv = abs(dot(n, view_dir));
    vec3 lit = rgb * (shading.x + shading.y * nv) + vec3(shading.z * pow(nv, shading.w));
    return clamp(lit, 0.0, 1.0);
}
