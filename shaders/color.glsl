// color.glsl: colour-space helpers shared by display and error passes.
#ifndef GHOST_COLOR_GLSL
#define GHOST_COLOR_GLSL

// sRGB transfer function (IEC 61966-2-1), input clamped to [0, 1].
vec3 linearToSrgb(vec3 x) {
    x = clamp(x, 0.0, 1.0);
    return mix(12.92 * x, 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, greaterThan(x, vec3(0.0031308)));
}

// Rec. 709 luminance of linear RGB.
float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

#endif
