#pragma once
// GLSL 3.30 core sources of the frame renderer.
namespace snowdem::render::shaders {

/// Spheres as ray-cast impostors on camera-facing quads (instanced: 4 corners
/// per particle). Exact silhouette and depth under perspective and orthographic
/// projection; no point-sprite size limit (llvmpipe stops sprites at 255 px).
/// Attributes: 0 corner (vec2, per vertex), 1 centre xyz + radius (per instance,
/// slope frame, m), 2 colour (RGBA8, per instance).
extern const char* const kSphereVertex;
extern const char* const kSphereFragment;

/// Lit triangle meshes (the board, the slope). Attributes: 0 position (model
/// frame, m), 1 normal, 2 colour. With `grid` on, draws lines every grid_m in
/// slope x and y (the slope's scale).
extern const char* const kMeshVertex;
extern const char* const kMeshFragment;

}  // namespace snowdem::render::shaders
