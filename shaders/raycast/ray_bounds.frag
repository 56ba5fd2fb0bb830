// Writes (t, -t) for the ray parameter t of each occupied-brick face into one RG32F target
// blended with MIN: red ends as the first occupied t, green as minus the last.
// PERSPECTIVE: t is the distance from the eye; otherwise the distance from the eye plane.
in vec3 v_world;
uniform vec3 u_eye;
uniform vec3 u_forward;
layout(location = 0) out vec2 o_bounds;

void main() {
#if PERSPECTIVE
    float t = length(v_world - u_eye);
#else
    float t = dot(v_world - u_eye, u_forward);
#endif
    o_bounds = vec2(t, -t);
}
