// math: constants and tiny helpers shared by the GLSL library.
#ifndef GHOST_MATH_GLSL
#define GHOST_MATH_GLSL

const float kPi = 3.14159265358979323846;
const float kInvPi = 0.31830988618379067154;
const float kInv2Pi = 0.15915494309189533577;
const float kInf = 1.0 / 0.0;

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }
float maxComponent(vec3 c) { return max(c.x, max(c.y, c.z)); }
bool isFiniteVec(vec3 v) { return !any(isnan(v)) && !any(isinf(v)); }

#endif
