#pragma once
// Filling a fresh allocation's pages in one call instead of one page fault per page: on the
// virtual machines castor's sweeps run on a fault costs several times a page filled this way
// (benchmarks/README.md, "Sweeps", measures both), and a sweep's runs are fresh processes, so
// every page a run writes first is a fault. Best effort: where the system cannot, nothing happens.

#include <cstddef>
#include <vector>

namespace castor {

/// Asks the kernel to map the whole pages inside [data, data + bytes) for writing now.
void prefaultPages(void* data, std::size_t bytes);

/// v.reserve(n) with the new buffer's pages filled at once, for a table that grows to n elements
/// next (its elements are constructed as it grows, each page written once).
template <class T>
void reservePrefaulted(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) {
    v.reserve(n);
    prefaultPages(v.data(), v.capacity() * sizeof(T));
  }
}

/// v.resize(n) with the new buffer's pages filled at once (for large tables written right after).
template <class T>
void resizePrefaulted(std::vector<T>& v, std::size_t n) {
  reservePrefaulted(v, n);
  v.resize(n);
}

}  // namespace castor
