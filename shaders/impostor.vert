// paprsek ID pass, spheres as impostors: one screen-facing quad per sphere that covers its
// silhouette. The silhouette cone from the eye meets the plane through the centre, normal to the
// view direction, in a circle of radius r d / sqrt(d^2 - r^2); the quad holds that circle, a
// little enlarged against rounding. The fragment shader intersects the true sphere.
#version 450 core

layout(location = 0) in vec3 position;        // unit quad corner, (+-1, +-1, 0)
layout(location = 1) in mat4 worldFromProxy;  // column 3: centre; [0][0]: radius
layout(location = 5) in uint objectId;

uniform mat4 clipFromWorld;
uniform vec3 eye;

flat out uint vObjectId;
flat out vec4 vSphere;  // centre, radius
out vec3 vWorld;        // the quad's point: the ray through this fragment passes it

void main() {
    vec3 centre = worldFromProxy[3].xyz;
    float radius = worldFromProxy[0][0];
    vec3 w = centre - eye;
    float d = length(w);
    vec3 f = w / d;
    vec3 helper = abs(f.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 right = normalize(cross(f, helper));
    vec3 up = cross(right, f);
    float extent = 1.02 * radius * d / sqrt(max(d * d - radius * radius, 1e-30));
    vWorld = centre + extent * (position.x * right + position.y * up);
    vObjectId = objectId;
    vSphere = vec4(centre, radius);
    gl_Position = clipFromWorld * vec4(vWorld, 1.0);
}
