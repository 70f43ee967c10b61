// tools/huge_heap.cpp — the command line's heap on transparent huge pages (tcmalloc builds).
//
// tcmalloc takes memory from the system in chunks; each chunk is marked MADV_HUGEPAGE (a hint,
// ignored where THP is off) so that the kernel backs it with 2 MB pages. Measured on this kind
// of machine (a VM where the first write to a 4 KB page costs 10–16 µs, bench/page_cost): fresh
// memory costs about a third less per byte on huge pages, and after a fork — the light pass's
// workers — the caller's first write to a huge page that its child no longer shares is one fault
// per 2 MB instead of one per 4 KB (0.06 µs per 4 KB instead of 18.7 µs). The caller writes
// into the scene's and the maps' nodes everywhere after the pass (the next light's pass, the
// writers), so without this it paid a fault for nearly every page of its heap after each fork.
#include "commands.h"

#ifdef SCIAGRAPH_HUGE_HEAP
#include <gperftools/malloc_extension.h>
#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace {

class HugeHeap : public SysAllocator {
 public:
  explicit HugeHeap(SysAllocator* next) : next_(next) {}
  // Whole, aligned 2 MB pages: a range the kernel faults in before all of its 2 MB is marked
  // gets 4 KB pages (measured: a quarter of the heap on huge pages when chunks were marked as
  // they came). The caller (tcmalloc's page heap) takes the extra through actual_size.
  void* Alloc(size_t size, size_t* actual_size, size_t alignment) override {
    constexpr size_t huge = size_t{2} << 20;
    void* p = actual_size ? next_->Alloc((size + huge - 1) & ~(huge - 1), actual_size, alignment > huge ? alignment : huge)
                          : nullptr;
    if (!p) p = next_->Alloc(size, actual_size, alignment);
    if (p) {
      const std::uintptr_t page = 4096;
      const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p) & ~(page - 1);
      const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(p) + (actual_size ? *actual_size : size);
      madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);  // a hint: its failure changes nothing
    }
    return p;
  }

 private:
  SysAllocator* next_;
};

}  // namespace

void sciagraph::tools::use_huge_heap() {
  MallocExtension* m = MallocExtension::instance();
  SysAllocator* next = m->GetSystemAllocator();
  if (!next) return;  // a malloc without pluggable system allocators
  // Never destroyed: tcmalloc may still grow its heap during other objects' destruction at exit.
  alignas(HugeHeap) static unsigned char storage[sizeof(HugeHeap)];
  m->SetSystemAllocator(new (storage) HugeHeap(next));
}
#else
void sciagraph::tools::use_huge_heap() {}
#endif
