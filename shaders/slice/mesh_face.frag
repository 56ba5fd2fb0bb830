// A mesh surface of a BSP cell in the cell slicer (thesis 002 Algorithm 6): the cell's
// mesh faces towards the eye are drawn before its slabs, those away from it after, each
// adding the crossing's colour (cells/mesh_surface.glsl) under what lies in front.
// Defines: PERSPECTIVE, NUM_MESHES (>= 1).
#include "common/shading.glsl"
#include "cells/mesh_surface.glsl"
#include "common/pixel_ray.glsl"

layout(early_fragment_tests) in; // early termination's stencil test

flat in vec4 v_data; // (outward unit normal, mesh index)
layout(location = 0) out vec4 o_color;

void main() {
    vec3 origin, dir;
    pixel_ray(origin, dir);
    o_color = surface_color(encode_surface(int(v_data.w), v_data.xyz, -dir));
}
