#pragma once
// glibc's heap settings for castor's own programs when they render (castor run --video, castor
// render, castor view, castor_bench's render benchmarks). llvmpipe allocates and frees its
// per-frame bins on the heap, and glibc's default trim threshold hands that memory back to the
// kernel every frame and page-faults it in again; these settings keep freed heap memory instead
// (benchmarks/README.md, "Rendering"). They are process-wide, so the libraries never set them: a
// program that embeds castor keeps its own malloc.

#include <malloc.h>

namespace castor::tools {

inline void keepFreedHeapForRendering() {
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
}

}  // namespace castor::tools
