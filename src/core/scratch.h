// Uninitialised arrays for the hot loops: a tile's rays, hits and surface points are written
// before they are read, but as plain arrays their types' default member initialisers would clear
// them on every tile (a memset of a few kilobytes per packet and level of reflection, measured in
// docs/performance.md). Only for trivially copyable, trivially destructible types.
#pragma once

#include <cstddef>
#include <type_traits>

namespace paprsek {

template <class T, std::size_t N>
struct Scratch {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                  "scratch holds plain values");
    union {
        T items[N];
    };
    Scratch() {}  // leaves the items unwritten
    T& operator[](std::size_t i) { return items[i]; }
    const T& operator[](std::size_t i) const { return items[i]; }
    T* data() { return items; }
    const T* data() const { return items; }
};

}  // namespace paprsek
