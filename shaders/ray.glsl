// ray: the ray type every tracer uses, and the robust origin offset that keeps a ray leaving a surface from
// hitting it again (Waechter & Binder 2019, mirrored from framework/scene/BVH.cpp offsetRayOrigin).
#ifndef GHOST_RAY_GLSL
#define GHOST_RAY_GLSL

struct Ray {
    vec3 o; float tMin;
    vec3 d; float tMax;  // hits count for t in (tMin, tMax)
};

Ray makeRay(vec3 o, vec3 d, float tMin, float tMax) {
    Ray r;
    r.o = o, r.d = d, r.tMin = tMin, r.tMax = tMax;
    return r;
}

// The interval of the ray inside the box [lo, hi], clipped to [ray.tMin, ray.tMax]; false when it misses.
// NaN-safe for axis-parallel rays, as the BVH slab test.
bool rayClipBox(Ray ray, vec3 lo, vec3 hi, out float t0, out float t1) {
    vec3 invD = 1.0 / ray.d;
    vec3 ta = (lo - ray.o) * invD, tb = (hi - ray.o) * invD;
    vec3 tn = min(ta, tb), tf = max(ta, tb);
    t0 = ray.tMin, t1 = ray.tMax;
    for (int a = 0; a < 3; ++a) {
        t0 = tn[a] > t0 ? tn[a] : t0;
        t1 = tf[a] < t1 ? tf[a] : t1;
    }
    return t0 < t1;
}

// Moves p off a surface along its geometric normal n (pointing to the side the new ray leaves on) by a few ulps.
vec3 offsetRayOrigin(vec3 p, vec3 n) {
    const float kOrigin = 1.0 / 32.0, kFloatScale = 1.0 / 65536.0, kIntScale = 256.0;
    ivec3 offset = ivec3(kIntScale * n);
    vec3 moved = intBitsToFloat(floatBitsToInt(p) + mix(offset, -offset, lessThan(p, vec3(0.0))));
    return mix(moved, p + kFloatScale * n, lessThan(abs(p), vec3(kOrigin)));
}

#endif
