//! The `clutterbench` command: everything is in [`clutterbench::cli`].
fn main() {
    clutterbench::cli::main();
}
