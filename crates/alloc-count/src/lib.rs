//! A global allocator for tests: the system allocator, counting the allocations (`alloc`,
//! `alloc_zeroed`, `realloc`) made by the current thread while counting is on, so that
//! parallel tests in one binary do not see each other's.
//!
//! ```
//! use corners_alloc_count::count_allocations;
//! // Without `#[global_allocator] static A: Counting = Counting;` nothing is counted.
//! let (n, v) = count_allocations(|| vec![1u8; 4]);
//! assert_eq!((n, v.len()), (0, 4));
//! ```

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

/// The counting allocator; install it with `#[global_allocator]`.
pub struct Counting;

fn note() {
    // `try_with`: the thread's locals may be gone (thread exit); const-initialised thread
    // locals never allocate.
    let _ = COUNTING.try_with(|on| {
        if on.get() {
            let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        }
    });
}

// SAFETY: every call is forwarded unchanged to `System`, which upholds `GlobalAlloc`'s
// contract; the counting touches only const-initialised thread locals (no allocation, no
// reentrancy).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: the caller's guarantees for `layout` are `System`'s.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: as `alloc`.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        // SAFETY: `ptr` and `layout` come from this allocator, that is from `System`.
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as `realloc`.
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// Runs `f` and returns how many allocations this thread made during it (0 unless
/// [`Counting`] is the global allocator), with `f`'s result.
pub fn count_allocations<T>(f: impl FnOnce() -> T) -> (usize, T) {
    COUNT.with(|c| c.set(0));
    COUNTING.with(|on| on.set(true));
    let out = f();
    COUNTING.with(|on| on.set(false));
    (COUNT.with(Cell::get), out)
}
