// The scene's clip planes (render/common/gpu_volume.hpp's ClipUniforms): world planes (n, w),
// each cutting one volume, which is kept where dot(n, p) + w >= 0. Define NUM_CLIPS (0..).
#if NUM_CLIPS > 0
uniform vec4 u_clip[NUM_CLIPS];       // world plane (n, w)
uniform int u_clip_volume[NUM_CLIPS]; // the volume each one clips
#endif

// Volume i's ray parameter interval `t` along the world ray origin + t dir, cut by its clip
// planes (empty, t.y <= t.x, when a plane cuts all of it).
vec2 clip_ray_interval(int i, vec2 t, vec3 origin, vec3 dir) {
#if NUM_CLIPS > 0
    for (int c = 0; c < NUM_CLIPS; ++c) {
        if (u_clip_volume[c] != i)
            continue;
        const float d0 = dot(u_clip[c].xyz, origin) + u_clip[c].w, dd = dot(u_clip[c].xyz, dir);
        if (dd > 0.0)
            t.x = max(t.x, -d0 / dd);
        else if (dd < 0.0)
            t.y = min(t.y, -d0 / dd);
        else if (d0 < 0.0)
            t.y = -1e30;
    }
#endif
    return t;
}

// Whether world point p of volume i is cut away by one of its clip planes.
bool clipped_away(int i, vec3 p) {
#if NUM_CLIPS > 0
    for (int c = 0; c < NUM_CLIPS; ++c)
        if (u_clip_volume[c] == i && dot(u_clip[c].xyz, p) + u_clip[c].w < 0.0)
            return true;
#endif
    return false;
}
