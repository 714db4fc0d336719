//! Memory-allocator settings of the `clutterbench` binary.

/// candle allocates a fresh buffer for every tensor op, and glibc's malloc gives the big ones
/// back to the kernel and maps them anew each time, so every op page-faults and zeroes its
/// memory again (~15% of a G2N2 training step). Keep freed memory in the process instead:
/// big blocks come from the heap, and its top is not trimmed. Only glibc; elsewhere a no-op.
pub fn keep_freed_memory() {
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
