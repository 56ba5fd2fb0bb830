// Gradient shading: the GLSL copy of include/volfuse/shading.hpp (keep the two equal).
// gradient: world-space gradient of s; view_dir: unit vector from the sample to the eye.
// shading: (ambient, diffuse, specular, shininess).
const float kGradientEpsilon = 1e-3;

// |n . v| with the continuous normal n = g / sqrt(|g|^2 + eps^2).
float facing(vec3 gradient, vec3 view_dir) {
    vec3 n = gradient * inversesqrt(dot(gradient, gradient) + kGradientEpsilon * kGradientEpsilon);
    return abs(dot(n, view_dir));
}

// Blinn-Phong for a facing value nv = |n . v|.
vec3 shade_facing(vec4 shading, vec3 rgb, float nv) {
    vec3 lit = rgb * (shading.x + shading.y * nv) + vec3(shading.z * pow(nv, shading.w));
    return clamp(lit, 0.0, 1.0);
}

vec3 shade(vec4 shading, vec3 rgb, vec3 gradient, vec3 view_dir) {
    return shade_facing(shading, rgb, facing(gradient, view_dir));
}

// The same for a premultiplied sample c = (alpha rgb, alpha): alpha shade(rgb), using
// alpha clamp(x, 0, 1) = clamp(alpha x, 0, alpha).
vec4 shade_premultiplied(vec4 shading, vec4 c, vec3 gradient, vec3 view_dir) {
    float nv = facing(gradient, view_dir);
    vec3 lit = c.rgb * (shading.x + shading.y * nv) + vec3(c.a * shading.z * pow(nv, shading.w));
    return vec4(clamp(lit, 0.0, c.a), c.a);
}
