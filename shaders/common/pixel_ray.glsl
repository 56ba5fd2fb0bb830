// The primary ray through the centre of the current pixel (DESIGN.md §1: pixel centres at
// (x + 0.5, y + 0.5)). Perspective: from the eye, unit direction; orthographic: from the
// eye plane along u_forward. Define PERSPECTIVE (0 or 1); COMPUTE_STAGE in compute
// shaders (no gl_FragCoord there: use pixel_ray_at).
uniform vec2 u_image_size;
uniform vec3 u_eye;
uniform vec3 u_right; // scaled by the half-width of the image plane at distance 1 (or
uniform vec3 u_up;    // at the eye plane for orthographic), so ndc maps straight to rays
uniform vec3 u_forward;

// The ray through window position `frag_coord` (a pixel centre is (x + 0.5, y + 0.5)).
void pixel_ray_at(vec2 frag_coord, out vec3 origin, out vec3 dir) {
    const vec2 ndc = frag_coord / u_image_size * 2.0 - 1.0;
#if PERSPECTIVE
    origin = u_eye;
    dir = normalize(u_forward + ndc.x * u_right + ndc.y * u_up);
#else
    origin = u_eye + ndc.x * u_right + ndc.y * u_up;
    dir = u_forward;
#endif
}

#ifndef COMPUTE_STAGE
void pixel_ray(out vec3 origin, out vec3 dir) {
    pixel_ray_at(gl_FragCoord.xy, origin, dir);
}
#endif

// The ray parameter where the ray meets the plane (n, w) (points p with dot(n, p) + w = 0).
float plane_t(vec4 plane, vec3 origin, vec3 dir) {
    return -(dot(plane.xyz, origin) + plane.w) / dot(plane.xyz, dir);
}
