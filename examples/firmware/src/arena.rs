//! The static arena the regulation's workspace allocates from: a bump allocator over
//! [`GRASPC_ARENA_BYTES`] bytes of static memory that never calls malloc or free, counts its
//! allocations (so the C caller can show that `RegulateWorkspace::run` makes none) and
//! records the bytes it handed out at most (the arena a firmware must reserve).
//!
//! Why not a crate: `embedded-alloc` (the usual choice) is a general heap (free lists or
//! TLSF) that locks through the `critical-section` crate, which a hosted static library
//! has no sound implementation of without std, and it neither counts allocations nor
//! reports its high-water mark. The workspace allocates all its buffers in
//! `RegulateWorkspace::new` and frees them all when it is dropped, so a bump allocator
//! fits that pattern exactly: freeing is a counter decrement, and when the last live
//! allocation is freed the arena starts again from its beginning (so the C function can
//! be called any number of times; a firmware that regulates repeatedly would rather keep
//! one workspace and call `run` on it).

use core::alloc::{GlobalAlloc, Layout};
use core::cell::UnsafeCell;
use core::ptr::null_mut;
use core::sync::atomic::{AtomicUsize, Ordering};

/// Size of the arena: room for the rrr2d regulation's workspace (about half of it
/// without contact constraints, three quarters with them; `scripts/firmware-test`
/// reports the figures).
pub const GRASPC_ARENA_BYTES: usize = 128 * 1024;

/// `state` packs the offset of the first free byte (low [`TOP_BITS`] bits) and the
/// number of live allocations (the bits above), so one compare-and-swap moves both.
const TOP_BITS: u32 = 20;
const TOP_MASK: usize = (1 << TOP_BITS) - 1;
const MAX_LIVE: usize = usize::MAX >> TOP_BITS;
const _: () = assert!(GRASPC_ARENA_BYTES <= TOP_MASK);

/// The arena's memory, aligned for any scalar type (larger alignments are served by
/// aligning the address).
#[repr(C, align(16))]
struct Memory(UnsafeCell<[u8; GRASPC_ARENA_BYTES]>);

/// A bump allocator over a static arena (see the module's documentation).
pub struct Arena {
    memory: Memory,
    /// Live allocations << TOP_BITS | offset of the first free byte.
    state: AtomicUsize,
    /// Allocations ever made.
    allocations: AtomicUsize,
    /// Largest offset of the first free byte ever reached: the bytes used.
    peak: AtomicUsize,
}

// SAFETY: the memory is only reached through pointers handed out by `alloc`, each to a
// region no other live allocation overlaps (the compare-and-swap on `state` reserves it
// atomically); the bookkeeping is atomic.
unsafe impl Sync for Arena {}

impl Arena {
    /// An empty arena.
    pub const fn new() -> Self {
        Arena {
            memory: Memory(UnsafeCell::new([0; GRASPC_ARENA_BYTES])),
            state: AtomicUsize::new(0),
            allocations: AtomicUsize::new(0),
            peak: AtomicUsize::new(0),
        }
    }

    /// Allocations made so far (a counter that only grows).
    pub fn allocations(&self) -> usize {
        self.allocations.load(Ordering::Relaxed)
    }

    /// The most bytes of the arena ever in use at once (alignment padding included).
    pub fn peak_bytes(&self) -> usize {
        self.peak.load(Ordering::Relaxed)
    }
}

impl Default for Arena {
    fn default() -> Self {
        Self::new()
    }
}

// SAFETY: `alloc` returns either null or a pointer to `layout.size()` bytes inside the
// arena at an address that is a multiple of `layout.align()`, reserved by one atomic
// compare-and-swap past every other live allocation, so live allocations never overlap;
// the region is reused only after every allocation has been freed (the live count,
// moved in the same atomic word as the offset, reaches 0), and the acquire-release
// ordering of that swap makes the old owner's accesses happen before the new owner's.
// A request that does not fit (or whose end or alignment overflows) gets null, as the
// trait asks.
unsafe impl GlobalAlloc for Arena {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let base = self.memory.0.get().cast::<u8>();
        let base_addr = base as usize;
        let mut cur = self.state.load(Ordering::Acquire);
        loop {
            let (live, top) = (cur >> TOP_BITS, cur & TOP_MASK);
            let Some(start) = base_addr
                .checked_add(top)
                .and_then(|a| a.checked_next_multiple_of(layout.align()))
            else {
                return null_mut();
            };
            let offset = start - base_addr;
            let end = match offset.checked_add(layout.size()) {
                Some(e) if e <= GRASPC_ARENA_BYTES && live < MAX_LIVE => e,
                _ => return null_mut(),
            };
            let new = ((live + 1) << TOP_BITS) | end;
            match self
                .state
                .compare_exchange_weak(cur, new, Ordering::AcqRel, Ordering::Acquire)
            {
                Ok(_) => {
                    self.allocations.fetch_add(1, Ordering::Relaxed);
                    self.peak.fetch_max(end, Ordering::Relaxed);
                    // SAFETY: offset + size <= GRASPC_ARENA_BYTES: inside the arena's memory
                    return unsafe { base.add(offset) };
                }
                Err(now) => cur = now,
            }
        }
    }

    unsafe fn dealloc(&self, _ptr: *mut u8, _layout: Layout) {
        // the memory itself is reclaimed only when nothing is live any more
        let mut cur = self.state.load(Ordering::Acquire);
        loop {
            let live = cur >> TOP_BITS;
            // live >= 1: the caller frees an allocation of this arena (the trait's contract)
            let new = if live <= 1 {
                0
            } else {
                ((live - 1) << TOP_BITS) | (cur & TOP_MASK)
            };
            match self
                .state
                .compare_exchange_weak(cur, new, Ordering::AcqRel, Ordering::Acquire)
            {
                Ok(_) => return,
                Err(now) => cur = now,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Alignment, exhaustion (null, not a panic), counting, and reuse after everything
    /// is freed, on an arena that is not the global allocator.
    #[test]
    fn the_arena_aligns_counts_refuses_and_resets() {
        let a = Box::new(Arena::new());
        let l8 = Layout::from_size_align(24, 8).unwrap();
        let l64 = Layout::from_size_align(8, 64).unwrap();
        // SAFETY: non-zero sizes; every pointer is freed with its own layout
        unsafe {
            let p = a.alloc(l8);
            let q = a.alloc(l64);
            assert!(!p.is_null() && !q.is_null());
            assert_eq!(q as usize % 64, 0);
            assert!(q as usize >= p as usize + 24, "no overlap");
            assert_eq!(a.allocations(), 2);
            let too_big = Layout::from_size_align(GRASPC_ARENA_BYTES, 8).unwrap();
            assert!(a.alloc(too_big).is_null());
            assert_eq!(a.allocations(), 2, "a refused request is not counted");
            a.dealloc(p, l8);
            // still one live allocation: nothing is reused
            let r = a.alloc(l8);
            assert!(r as usize >= q as usize + 8);
            a.dealloc(q, l64);
            a.dealloc(r, l8);
            // all freed: the arena starts again
            let s = a.alloc(too_big);
            assert!(!s.is_null());
            assert!(a.peak_bytes() == GRASPC_ARENA_BYTES);
            a.dealloc(s, too_big);
        }
    }
}
