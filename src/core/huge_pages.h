#pragma once
// Transparent huge pages for large buffers: call on freshly reserved, untouched memory so the first
// touch faults it in 2 MB at a time instead of 4 kB (on virtual machines page faults dominate the
// cost of filling CT-sized buffers). A hint only: does nothing for small ranges or where unsupported.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <sys/mman.h>

namespace likeness {

// Advises huge pages for the whole 2 MB pages inside [data, data + bytes) when bytes >= 8 MB.
inline void adviseHugePages(const void* data, std::size_t bytes) {
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    if (bytes < 4 * kHuge) return;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// Resizes an empty vector to n value-initialised elements, with huge pages advised first.
template <class T, class A>
void resizeWithHugePages(std::vector<T, A>& v, std::size_t n) {
    if (v.empty() && v.capacity() < n) {
        v.reserve(n);
        adviseHugePages(v.data(), n * sizeof(T));
    }
    v.resize(n);
}

}  // namespace likeness
