// The A-buffer fill (seed 003 §3.1): every fragment of the shaded geometry and of the
// volume boxes (front faces: entries, back faces: exits) is appended to its pixel's list
// and counted. Fragments beyond their pool segment's capacity are counted but not stored,
// so the renderer sees the overflow and fills again with segments of the counted size.
// Defines: PERSPECTIVE, VOLUME_FACES (1: the draw is volume u_volume's box), FILL_SEGMENTS.
#include "abuffer/abuffer_common.glsl"
#include "common/shading.glsl"

in vec3 v_world;
uniform vec3 u_eye;
uniform vec3 u_forward;
#if VOLUME_FACES
uniform int u_volume;
#else
uniform vec4 u_material; // rgb, opacity
uniform vec4 u_shading;  // ambient, diffuse, specular, shininess
uniform bool u_shaded;
#endif

void main() {
#if PERSPECTIVE
    const float t = length(v_world - u_eye);
    const vec3 view_dir = normalize(u_eye - v_world);
#else
    const float t = dot(v_world - u_eye, u_forward);
    const vec3 view_dir = -u_forward;
#endif
#if VOLUME_FACES
    // A face behind the eye plane (orthographic) acts at t = 0: an entry there means the
    // ray starts inside, an exit that it never enters.
    const vec4 c = vec4(0.0, 0.0, 0.0, -float(2 * u_volume + (gl_FrontFacing ? 1 : 2)));
#else
    if (t < 0.0)
        return; // geometry behind the eye plane
    // The flat normal of the triangle (the reference shades with it too).
    const vec3 n = cross(dFdx(v_world), dFdy(v_world));
    const vec3 rgb = u_shaded ? shade_facing(u_shading, u_material.rgb,
                                             abs(dot(normalize(n), view_dir)))
                              : u_material.rgb;
    const vec4 c = vec4(rgb * u_material.a, u_material.a);
#endif
    const uint p = pixel_index(ivec2(gl_FragCoord.xy));
    atomicAdd(pixels[p].depth, 1u);
    const uvec2 tile = uvec2(gl_FragCoord.xy) / 64u;
    const uint segment = (tile.x + tile.y) % uint(FILL_SEGMENTS);
    const uint slot = atomicAdd(segment_count[16u * segment], 1u);
    if (slot < capacity) {
        const uint index = segment * capacity + slot;
        const uint next = atomicExchange(pixels[p].head, index);
        pool[index] =
            Fragment(next, floatBitsToUint(max(t, 0.0)), packHalf2x16(c.rg), packHalf2x16(c.ba));
    }
}
