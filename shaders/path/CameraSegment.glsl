// CameraSegment: how a shifted sample's camera segment (segment 0, from the camera to x_1) is traced in the offset
// domain (PathParams.cameraMode of path/NullScatteringPath.glsl, the `camera` word of restir/GhostReservoir.glsl).
#ifndef GHOST_CAMERA_SEGMENT_GLSL
#define GHOST_CAMERA_SEGMENT_GLSL

const uint kCameraReplay = 0u;    // random replay of delta tracking from the offset's camera ray
const uint kCameraToVolume = 1u;  // forced nulls to a medium vertex at the base's distance t_1 along the offset's ray
const uint kCameraThrough = 2u;   // forced nulls to wherever the offset's camera ray ends (no real collision)

#endif
