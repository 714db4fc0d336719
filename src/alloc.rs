//! Memory-allocator settings of the `clutterbench` binary.

/// Rust's allocations go to mimalloc, which keeps freed memory for reuse. With glibc's
/// malloc, even tuned as below, a planner running on a rayon worker (another malloc arena)
/// had every big tensor buffer mapped and zeroed anew by the kernel: 1.8 million page faults
/// and 22% of the CPU time of a 6gn block-dense trial went to the kernel. Outputs are the
/// same to the bit (results/bench/allocator.md). Declared in the library so that the
/// binary, the tests and the benchmarks all run on the same allocator.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// mimalloc's `mi_option_purge_delay` (its place in `mi_option_e` of mimalloc v3, the version
/// the sys crate builds, which leaves it unnamed; a test reads its default back).
const MI_OPTION_PURGE_DELAY: libmimalloc_sys::mi_option_t = 15;

/// What is still allocated through glibc's malloc (MuJoCo's C code) keeps its freed memory in
/// the process: big blocks come from the heap, and its top is not trimmed. (Before mimalloc
/// this was for candle's buffers: every op page-faulted and zeroed its memory again, ~15% of a
/// G2N2 training step.) Only glibc; elsewhere a no-op.
///
/// mimalloc gives freed memory back a second after it was freed; a training step's big buffers
/// then came back from the kernel freshly zeroed (a tenth of the CPU time in page faults), so
/// it never gives memory back. A process's resident set is then its peak.
pub fn keep_freed_memory() {
    // SAFETY: sets one of mimalloc's tuning options (any thread, any time).
    unsafe { libmimalloc_sys::mi_option_set(MI_OPTION_PURGE_DELAY, -1) };
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes malloc's tuning parameters; called before other threads
    // start allocating.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        // Blocks above the threshold would still be mapped anew each time: no mmap at all.
        libc::mallopt(libc::M_MMAP_MAX, 0);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 1 << 30);
        libc::mallopt(libc::M_TOP_PAD, 256 << 20);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_purge_delay_option_is_the_one_set() {
        // SAFETY: reads and sets mimalloc options.
        unsafe {
            assert_eq!(libmimalloc_sys::mi_option_get(MI_OPTION_PURGE_DELAY), 1000, "not mimalloc v3's purge_delay (default 1000 ms)");
            keep_freed_memory();
            assert_eq!(libmimalloc_sys::mi_option_get(MI_OPTION_PURGE_DELAY), -1);
        }
    }
}
