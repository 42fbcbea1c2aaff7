//! Counts the heap allocations of one thread, for tests that assert a code
//! path allocates nothing (a simulation or controller step after
//! initialisation), and measures how much a code path takes ([`usage`]:
//! its largest allocation and its peak of live bytes).
//!
//! A test binary installs the allocator once and measures with
//! [`allocations`]:
//!
//! ```
//! #[global_allocator]
//! static GLOBAL: alloc_count::CountingAllocator = alloc_count::CountingAllocator;
//!
//! fn main() {
//!     assert!(alloc_count::installed());
//!     let (sum, n) = alloc_count::allocations(|| [1.0f64; 8].iter().sum::<f64>());
//!     assert_eq!((sum, n), (8.0, 0));
//!     let (v, n) = alloc_count::allocations(|| vec![0u8; 16]);
//!     assert_eq!((v.len(), n), (16, 1));
//!     let ((), u) = alloc_count::usage(|| {
//!         let a = vec![0u8; 1000];
//!         drop(a);
//!         let _b = vec![0u8; 600];
//!     });
//!     assert_eq!((u.allocations, u.largest, u.peak), (2, 1000, 1000));
//! }
//! ```
//! Only the calling thread is counted,
//! so the test harness' own threads do not disturb the count.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::{Cell, RefCell};

/// The system allocator, counting allocations and reallocations of the
/// threads inside [`allocations`].
pub struct CountingAllocator;

thread_local! {
    // `const` initialisation: reading them never allocates.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static TRACING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    /// The largest block asked for while counting.
    static LARGEST: Cell<usize> = const { Cell::new(0) };
    /// Bytes allocated minus bytes freed while counting, and its maximum.
    static LIVE: Cell<isize> = const { Cell::new(0) };
    static PEAK: Cell<isize> = const { Cell::new(0) };
    /// Backtraces of the allocations inside [`allocation_sites`].
    static SITES: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

/// Counts one allocation of this thread of `size` bytes (`freed` of them
/// given back at once, as by a reallocation), with its backtrace when
/// tracing.
fn record(size: usize, freed: usize) {
    if !COUNTING.with(Cell::get) {
        return;
    }
    ALLOCATIONS.with(|n| n.set(n.get() + 1));
    LARGEST.with(|l| l.set(l.get().max(size)));
    let live = LIVE.with(|l| {
        let v = l.get() + size as isize - freed as isize;
        l.set(v);
        v
    });
    PEAK.with(|p| p.set(p.get().max(live)));
    if TRACING.with(Cell::get) {
        // Capturing allocates: not counted.
        COUNTING.with(|c| c.set(false));
        let trace = std::backtrace::Backtrace::force_capture().to_string();
        SITES.with(|s| s.borrow_mut().push(trace));
        COUNTING.with(|c| c.set(true));
    }
}

// SAFETY: every call is passed on to the system allocator unchanged; the
// counting touches only `const`-initialised thread-locals, never the heap
// (except the backtraces, taken with counting switched off).
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        record(layout.size(), 0);
        // SAFETY: the caller's layout, as `GlobalAlloc::alloc` requires it.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if COUNTING.with(Cell::get) {
            LIVE.with(|l| l.set(l.get() - layout.size() as isize));
        }
        // SAFETY: `ptr` came from `System` with this layout (every block
        // this allocator hands out does).
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        record(new_size, layout.size());
        // SAFETY: as in `dealloc`, with the caller's new size.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

/// Runs `f` and returns its result with the number of heap allocations it
/// made on this thread (0 unless [`CountingAllocator`] is the global
/// allocator: check with [`installed`]).
pub fn allocations<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ALLOCATIONS.with(Cell::get);
    COUNTING.with(|c| c.set(true));
    let out = f();
    COUNTING.with(|c| c.set(false));
    (out, ALLOCATIONS.with(Cell::get) - before)
}

/// What a code path took from the heap.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Usage {
    /// Allocations and reallocations.
    pub allocations: usize,
    /// The largest block asked for (bytes).
    pub largest: usize,
    /// The most bytes it held at once beyond what it started with.
    pub peak: usize,
}

/// Runs `f` and returns its result with what it took from the heap on
/// this thread (all 0 unless [`CountingAllocator`] is installed).
pub fn usage<T>(f: impl FnOnce() -> T) -> (T, Usage) {
    LARGEST.with(|l| l.set(0));
    LIVE.with(|l| l.set(0));
    PEAK.with(|p| p.set(0));
    let (out, allocations) = allocations(f);
    let usage = Usage {
        allocations,
        largest: LARGEST.with(Cell::get),
        peak: PEAK.with(Cell::get).max(0) as usize,
    };
    (out, usage)
}

/// Whether the counting allocator is installed: one deliberate allocation
/// is counted.
pub fn installed() -> bool {
    let (b, n) = allocations(|| std::hint::black_box(Box::new(1u64)));
    drop(b);
    n == 1
}

/// Runs `f` and returns its result with the backtrace of every heap
/// allocation it made on this thread: where an allocation-free path
/// allocates after all. The frames of the standard library are dropped.
pub fn allocation_sites<T>(f: impl FnOnce() -> T) -> (T, Vec<String>) {
    SITES.with(|s| s.borrow_mut().clear());
    TRACING.with(|c| c.set(true));
    let (out, _) = allocations(f);
    TRACING.with(|c| c.set(false));
    let sites = SITES.with(|s| s.take());
    let short = sites
        .iter()
        .map(|t| {
            t.lines()
                .filter(|l| {
                    let l = l.trim_start();
                    !l.starts_with("at ")
                        && !["std::", "core::", "alloc::", "test::", "alloc_count::"]
                            .iter()
                            .any(|p| l.split_once(": ").is_some_and(|(_, f)| f.starts_with(p)))
                })
                .take(12)
                .collect::<Vec<_>>()
                .join("\n")
        })
        .collect();
    (out, short)
}
