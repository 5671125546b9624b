// Large buffers and the page faults of filling them. On the project's VMs a first touch of a 4 KB
// page costs a few microseconds, so filling the buffers of a million-object scene (the scene file,
// its objects, the BVH) took longer in page faults than in work; asking for transparent huge pages
// (2 MB) makes that 512 times fewer faults. Advice only: where the kernel gives none, nothing
// changes.
#pragma once

#include <cstddef>

namespace paprsek {

// Asks that the 2 MB-aligned pages inside [p, p + bytes) be backed by huge pages. Call it before
// the buffer is first written; buffers under 4 MB are left alone.
void adviseHugePages(void* p, std::size_t bytes);

// adviseHugePages on a vector's storage, after reserve().
template <class Vector>
void adviseHugePages(Vector& v) {
    adviseHugePages(v.data(), v.capacity() * sizeof(*v.data()));
}

}  // namespace paprsek
