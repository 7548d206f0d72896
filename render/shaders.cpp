#include "shaders.h"

namespace snowdem::render::shaders {

const char* const kSphereVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec4 centre_radius;
layout(location = 2) in vec4 colour;
uniform mat4 view;
uniform mat4 projection;
uniform int ortho;
out vec3 v_position;            // eye space, on the quad
flat out vec3 v_centre;         // eye space
flat out float v_radius;
flat out vec3 v_colour;
void main() {
    vec3 c = (view * vec4(centre_radius.xyz, 1.0)).xyz;
    float r = centre_radius.w;
    // The quad faces the eye through the sphere's centre. Under perspective the
    // silhouette cone cuts that plane in a circle of radius r d / sqrt(d^2 - r^2).
    vec3 forward = ortho != 0 ? vec3(0.0, 0.0, -1.0) : normalize(c);
    vec3 helper = abs(forward.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 right = normalize(cross(forward, helper));
    vec3 up = cross(right, forward);
    float d2 = dot(c, c);
    float s = ortho != 0 ? r : r * sqrt(d2 / max(d2 - r * r, 1e-12));
    vec3 p = c + s * 1.02 * (corner.x * right + corner.y * up);
    v_position = p;
    v_centre = c;
    v_radius = r;
    v_colour = colour.rgb;
    gl_Position = projection * vec4(p, 1.0);
}
)";

const char* const kSphereFragment = R"(#version 330 core
in vec3 v_position;
flat in vec3 v_centre;
flat in float v_radius;
flat in vec3 v_colour;
uniform mat4 projection;
uniform int ortho;
uniform vec3 light_eye;   // unit, toward the light, eye space
out vec4 frag_colour;
void main() {
    // Ray from the eye (perspective) or from the image plane (orthographic).
    vec3 origin = ortho != 0 ? vec3(v_position.xy, 0.0) : vec3(0.0);
    vec3 dir = ortho != 0 ? vec3(0.0, 0.0, -1.0) : normalize(v_position);
    vec3 oc = origin - v_centre;
    float b = dot(oc, dir);
    float h = b * b - (dot(oc, oc) - v_radius * v_radius);
    if (h < 0.0) discard;
    vec3 hit = origin + (-b - sqrt(h)) * dir;
    vec3 n = (hit - v_centre) / v_radius;
    vec4 clip = projection * vec4(hit, 1.0);
    gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
    float diffuse = max(dot(n, light_eye), 0.0);
    vec3 half_vector = normalize(light_eye - dir);
    float specular = pow(max(dot(n, half_vector), 0.0), 40.0);
    vec3 lit = v_colour * (0.38 + 0.62 * diffuse) + vec3(0.18) * specular;
    frag_colour = vec4(min(lit, vec3(1.0)), 1.0);
}
)";

const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
uniform mat4 model;       // model -> slope frame (rigid)
uniform mat4 view;
uniform mat4 projection;
out vec3 v_slope;         // slope frame position (m)
out vec3 v_normal_eye;
out vec3 v_eye;           // eye space position
out vec3 v_colour;
void main() {
    vec4 world = model * vec4(position, 1.0);
    vec4 eye = view * world;
    v_slope = world.xyz;
    v_eye = eye.xyz;
    v_normal_eye = mat3(view) * mat3(model) * normal;
    v_colour = colour.rgb;
    gl_Position = projection * eye;
}
)";

const char* const kMeshFragment = R"(#version 330 core
in vec3 v_slope;
in vec3 v_normal_eye;
in vec3 v_eye;
in vec3 v_colour;
uniform vec3 light_eye;
uniform int ortho;
uniform int grid;         // 1: draw the slope's grid
uniform float grid_m;
out vec4 frag_colour;
void main() {
    vec3 n = normalize(v_normal_eye);
    vec3 dir = ortho != 0 ? vec3(0.0, 0.0, -1.0) : normalize(v_eye);
    if (dot(n, dir) > 0.0) n = -n;  // two-sided
    float diffuse = max(dot(n, light_eye), 0.0);
    float specular = pow(max(dot(n, normalize(light_eye - dir)), 0.0), 60.0);
    vec3 base = v_colour;
    if (grid != 0) {
        // anti-aliased lines every grid_m (a 1.5 px wide line whatever the distance)
        vec2 g = v_slope.xy / grid_m;
        vec2 w = fwidth(g);
        vec2 line = 1.0 - clamp(abs(fract(g - 0.5) - 0.5) / (1.5 * w), 0.0, 1.0);
        base = mix(base, base * 0.72, max(line.x, line.y));
    }
    vec3 lit = base * (0.40 + 0.60 * diffuse) + vec3(0.25) * specular;
    frag_colour = vec4(min(lit, vec3(1.0)), 1.0);
}
)";

}  // namespace snowdem::render::shaders
