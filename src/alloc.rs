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

/// How long mimalloc keeps freed memory before giving it back, in ms: an hour, longer than any
/// unit of work (a trial, an arrangement), so within one nothing is given back, and
/// [`release_freed_memory`] gives it back between them. (mimalloc's default, a second, had a
/// training step's big buffers come back from the kernel freshly zeroed: a tenth of the CPU
/// time in page faults. Never giving back, -1, also marks nothing for a later release, so the
/// resident set only grew: a 101-trial g2n2 run's peak rose from 269 to 312 MiB at trial 51
/// and stayed there.)
const KEEP_FREED_MS: std::ffi::c_long = 3_600_000;

/// What is still allocated through glibc's malloc (MuJoCo's C code) keeps its freed memory in
/// the process: big blocks come from the heap, and its top is not trimmed. (Before mimalloc
/// this was for candle's buffers: every op page-faulted and zeroed its memory again, ~15% of a
/// G2N2 training step.) The glibc part only on glibc; elsewhere a no-op.
///
/// Transparent huge pages are turned off for the process: mimalloc asks for them on its
/// arenas, and on this project's (virtual) machines each 2 MiB page's first touch cost more
/// kernel time than 512 small ones (a 100-arrangement g2n2 training epoch: 1.83 s of kernel
/// time with them, 0.39 s without, the same user time and weights).
pub fn keep_freed_memory() {
    // SAFETY: sets one of mimalloc's tuning options (any thread, any time).
    unsafe { libmimalloc_sys::mi_option_set(MI_OPTION_PURGE_DELAY, KEEP_FREED_MS) };
    #[cfg(target_os = "linux")]
    // SAFETY: prctl with PR_SET_THP_DISABLE only sets a flag of this process; on a kernel
    // without it the call fails and nothing changes.
    unsafe {
        libc::prctl(libc::PR_SET_THP_DISABLE, 1, 0, 0, 0);
    }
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

/// Gives the memory freed so far back to the system: the calling thread's mimalloc pages that
/// hold nothing, every arena's free memory, and glibc's free heap memory. Called by a worker
/// between units of work (after a trial, after an arrangement), so a long run's resident set
/// between them is what is still in use, not the largest unit so far; the next unit faults its
/// memory in once (a fraction of a percent of a trial).
pub fn release_freed_memory() {
    // SAFETY: mi_collect only frees what no one holds (any thread, any time).
    unsafe { libmimalloc_sys::mi_collect(true) };
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only returns free memory; glibc locks its arenas itself.
    unsafe {
        libc::malloc_trim(0);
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
            assert_eq!(libmimalloc_sys::mi_option_get(MI_OPTION_PURGE_DELAY), KEEP_FREED_MS);
            #[cfg(target_os = "linux")]
            assert_eq!(libc::prctl(libc::PR_GET_THP_DISABLE, 0, 0, 0, 0), 1, "transparent huge pages still allowed");
        }
    }
}
