// Large buffers and the page faults of filling them. On the project's VMs a first touch of a 4 KB
// page costs a few microseconds, so filling the buffers of a million-object scene (the scene file,
// its objects, the BVH) took longer in page faults than in work; asking for transparent huge pages
// (2 MB) makes that 512 times fewer faults. Advice only: where the kernel gives none, nothing
// changes.
#pragma once

#include <cstddef>
#include <thread>

namespace paprsek {

// Asks that the 2 MB-aligned pages inside [p, p + bytes) be backed by huge pages. Call it before
// the buffer is first written; buffers under 4 MB are left alone.
void adviseHugePages(void* p, std::size_t bytes);

// adviseHugePages on a vector's storage, after reserve().
template <class Vector>
void adviseHugePages(Vector& v) {
    adviseHugePages(v.data(), v.capacity() * sizeof(*v.data()));
}

// Faults in the pages of [p, p + bytes) on a thread of its own while this one goes on: the kernel
// zeroes each fresh page on the thread that first touches it, so a single-threaded loop that
// fills a large buffer (the parse's object descriptions, the scene's objects) leaves that work
// to the other core. The thread only asks the kernel to populate the range (it reads and writes
// nothing), so it changes no byte; it is joined when the object goes. Buffers under 4 MB, and
// kernels without MADV_POPULATE_WRITE (5.14), are left alone.
class Prefault {
  public:
    Prefault(void* p, std::size_t bytes);
    ~Prefault();
    Prefault(const Prefault&) = delete;
    Prefault& operator=(const Prefault&) = delete;

  private:
    std::thread thread_;
};

}  // namespace paprsek
