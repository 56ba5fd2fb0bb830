// Writes the ray parameter t of each occupied-brick face; attachment 0 is blended with
// MIN (first occupied t), attachment 1 with MAX (last occupied t).
// PERSPECTIVE: t is the distance from the eye; otherwise the distance from the eye plane.
in vec3 v_world;
uniform vec3 u_eye;
uniform vec3 u_forward;
layout(location = 0) out float o_t_min;
layout(location = 1) out float o_t_max;

void main() {
#if PERSPECTIVE
    float t = length(v_world - u_eye);
#else
    float t = dot(v_world - u_eye, u_forward);
#endif
    o_t_min = t;
    o_t_max = t;
}
