//! Counts the heap allocations of one thread, for tests that assert a code
//! path allocates nothing (a simulation or controller step after
//! initialisation).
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
    /// Backtraces of the allocations inside [`allocation_sites`].
    static SITES: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

/// Counts one allocation of this thread, with its backtrace when tracing.
fn record() {
    if !COUNTING.with(Cell::get) {
        return;
    }
    ALLOCATIONS.with(|n| n.set(n.get() + 1));
    if TRACING.with(Cell::get) {
        // Capturing allocates: not counted.
        COUNTING.with(|c| c.set(false));
        let trace = std::backtrace::Backtrace::force_capture().to_string();
        SITES.with(|s| s.borrow_mut().push(trace));
        COUNTING.with(|c| c.set(true));
    }
}

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        record();
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        record();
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
