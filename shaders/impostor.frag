// paprsek ID pass, spheres as impostors: the ray through the fragment against the true sphere
// (the form that does not cancel for small, distant spheres), the hit's reversed-Z depth
// (near / view depth, as the projection of the proxy meshes) and the object ID.
#version 450 core

flat in uint vObjectId;
flat in vec4 vSphere;
in vec3 vWorld;

uniform vec3 eye;
uniform vec3 forward;
uniform float nearPlane;

layout(location = 0) out uint outId;

void main() {
    vec3 dir = normalize(vWorld - eye);
    vec3 oc = eye - vSphere.xyz;
    float b = dot(oc, dir);
    vec3 closest = oc - b * dir;  // centre to the ray's nearest point, negated
    float h = vSphere.w * vSphere.w - dot(closest, closest);
    if (h < 0.0) discard;
    float t = -b - sqrt(h);
    if (t <= 0.0) discard;
    gl_FragDepth = nearPlane / (t * dot(dir, forward));
    outId = vObjectId;
}
