// Compiled (syntax only) by tests/house/shape_dispatch.sh: once as it is, which must compile, and
// once with each of the macros below, which must not. It proves that the shape dispatch is
// checked by the compiler: a visitor or a kernel that leaves one kind out is an error, not a
// silent default.
#include "geometry/shapes.h"

namespace paprsek {

// A kernel with an overload per kind, as each kind's file gives intersectShape and the rest.
inline int kernel(const Sphere&) {
    return 1;
}
inline int kernel(const Plane&) {
    return 2;
}
inline int kernel(const Box&) {
    return 3;
}
inline int kernel(const Mesh&) {
    return 4;
}
#ifndef DROP_KERNEL_OVERLOAD
inline int kernel(const Csg&) {
    return 5;
}
#endif

int throughKernel(const Shape& shape) {
    return visitShape(shape, [](const auto& s) { return kernel(s); });
}

int throughVisitor(const Shape& shape) {
    return visitShape(shape, Overloaded{
                                 [](const Sphere&) { return 1; },
                                 [](const Plane&) { return 2; },
                                 [](const Box&) { return 3; },
                                 [](const Mesh&) { return 4; },
#ifndef DROP_VISITOR_CASE
                                 [](const Csg&) { return 5; },
#endif
                             });
}

#ifdef DROP_SWITCH_CASE
// A switch over the kinds that forgets one (-Werror=switch).
int throughSwitch(const Shape& shape) {
    switch (shapeKind(shape)) {
        case ShapeKind::Sphere:
        case ShapeKind::Plane:
        case ShapeKind::Box:
        case ShapeKind::Mesh:
            return 1;
    }
    return 0;
}
#endif

}  // namespace paprsek
